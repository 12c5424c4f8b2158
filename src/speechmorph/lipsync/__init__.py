"""Lip-sync evaluation by facial landmarks, independent of the MMM: dlib's 68-point
landmarks (:mod:`.landmarks`) and the measures of the field (:mod:`.measures`)."""
