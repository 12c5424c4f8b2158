"""eSpeak NG's English phoneme mnemonics (``espeak-ng -x``, voice en-us) mapped to the ARPAbet
phones of the CMU dictionary that the aligner and the phone models use (stress left out).

One eSpeak phoneme maps to one or two ARPAbet phones (r-coloured vowels and diphthongs with a
schwa give two: ``A@`` -> ``AA R``). The table, in the order of eSpeak's phoneme file:

==========  =========  ==========================================
eSpeak      ARPAbet    as in
==========  =========  ==========================================
``a``       AE         trap
``aa``      AE         bath (en-us)
``a#``      AH         *a*bout
``A:``      AA         father
``A@``      AA R       start
``aI``      AY         price
``aI@``     AY ER      fire
``aI3``     AY ER      fire (rhotic)
``aU``      AW         mouth
``aU@``     AW ER      hour
``E``       EH         dress
``e@``      EH R       square
``eI``      EY         face
``@``       AH         comm*a*
``@2``      AH         *the*
``@5``      AH         to (reduced)
``@L``      AH L       bott*le*
``3``       ER         lett*er*
``3:``      ER         nurse
``i``       IY         happ*y*
``i:``      IY         fleece
``I``       IH         kit
``I#``      IH         b*e*tween
``I2``      IH         reduced *i*
``i@``      IY AH      id*ea*
``i@3``     IH R       near
``O:``      AO         thought
``O2``      AO         *o*ften
``O@``      AO R       north
``o@``      AO R       force
``OI``      OY         choice
``oU``      OW         goat
``0``       AA         lot (en-us)
``U``       UH         foot
``U@``      UH R       cure
``u:``      UW         goose
``V``       AH         strut
``t#``      T          flapped t (wa*t*er)
``t2``      T          reduced t
``*``       T          flap
``?``       T          glottal stop
``n-``      AH N       syllabic n (butt*on*)
``r-``      ER         syllabic r
``@-``      AH         syllabic schwa
``l/``      L          dark l
``x``       K          lo*ch*
``tS``      CH         church
``dZ``      JH         judge
``T``       TH         thin
``D``       DH         this
``S``       SH         ship
``Z``       ZH         vision
``N``       NG         sing
``j``       Y          yes
``h``       HH         hat
==========  =========  ==========================================

The other single letters (``p b t d k g f v s z m n l r w``) are their own ARPAbet phone; an
``r`` right after an r-coloured vowel (eSpeak's linking r, ``3 r`` in *temporal*) is dropped, as
the dictionary has it once.
"""

from __future__ import annotations

TABLE = {
    "a": "AE", "aa": "AE", "a#": "AH", "A:": "AA", "A@": "AA R", "aI": "AY", "aI@": "AY ER", "aI3": "AY ER",
    "aU": "AW", "aU@": "AW ER", "E": "EH", "e@": "EH R", "eI": "EY", "@": "AH", "@2": "AH", "@5": "AH",
    "@L": "AH L", "3": "ER", "3:": "ER", "i": "IY", "i:": "IY", "I": "IH", "I#": "IH", "I2": "IH", "i@": "IY AH",
    "i@3": "IH R", "O:": "AO", "O2": "AO", "O@": "AO R", "o@": "AO R", "OI": "OY", "oU": "OW", "0": "AA",
    "U": "UH", "U@": "UH R", "u:": "UW", "V": "AH", "t#": "T", "t2": "T", "*": "T", "?": "T", "n-": "AH N",
    "r-": "ER", "@-": "AH", "l/": "L", "x": "K", "tS": "CH", "dZ": "JH", "T": "TH", "D": "DH", "S": "SH", "Z": "ZH", "N": "NG",
    "j": "Y", "h": "HH",
    **{c: c.upper() for c in "pbtdkgfvszmnlrw"},
}
#: Marks in eSpeak's output that are not phonemes: primary and secondary stress, pauses, linking.
MARKS = "',%=_:;!|"


def to_arpabet(phonemes: list[str]) -> list[str]:
    """ARPAbet phones of one word's eSpeak phonemes (as ``espeak-ng -x --sep=_`` splits them).

    Raises ValueError naming a phoneme the table does not know."""
    out = []
    for ph in phonemes:
        ph = ph.lstrip("',%=")
        if not ph or all(c in MARKS for c in ph):
            continue
        if ph not in TABLE:
            raise ValueError(f"eSpeak phoneme {ph!r} has no ARPAbet equivalent in speechmorph.align.arpabet.TABLE")
        for phone in TABLE[ph].split():
            if not (phone == "R" and out and out[-1] in ("R", "ER")):    # eSpeak links r after r-coloured vowels
                out.append(phone)
    return out
