"""The physics: the lumped chain's right-hand side and bit friction (:mod:`.chain`),
ROP eq. 6 (:mod:`.rop`), steady rotations (:mod:`.steady`), natural modes (:mod:`.modes`)
and the locked-bit look-ahead (:mod:`.lookahead`).
"""
