"""A talking-face corpus generator with ground truth (the default, built-in corpus).

A procedural face whose mouth is driven by three articulatory parameters (jaw
opening, lip width, protrusion) through a known smooth displacement field, an
inner-mouth layer (cavity, teeth, tongue) that no flow explains, per-phone
targets followed by a damped second-order articulator, small smooth head motion
(a homography per frame), blinks, sensor noise, and a formant-synthesised audio
track timed to the phones. Everything is deterministic from ``seed``.
"""
