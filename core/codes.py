"""Core's own small codes. Each façade translates its enums into these with a table.

The numbering is core's; neither GL's nor D3D's order is assumed (D3D's stencil ops are
not in GL's order).
"""

# Comparison functions, used as `a FUNC b`: stencil passes `(ref & mask) FUNC (stored & mask)`,
# depth passes `incoming FUNC stored`, alpha passes `fragment_alpha FUNC reference`.
NEVER, LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS = range(8)

# Stencil operations. *_SAT clamp to [0, 2^bits - 1]; *_WRAP wrap modulo 2^bits.
KEEP, ZERO, REPLACE, INCR_SAT, DECR_SAT, INVERT, INCR_WRAP, DECR_WRAP = range(8)

# Blend factors.
(BF_ZERO, BF_ONE, BF_SRC_COLOR, BF_ONE_MINUS_SRC_COLOR, BF_DST_COLOR, BF_ONE_MINUS_DST_COLOR,
 BF_SRC_ALPHA, BF_ONE_MINUS_SRC_ALPHA, BF_DST_ALPHA, BF_ONE_MINUS_DST_ALPHA,
 BF_SRC_ALPHA_SATURATE, BF_CONSTANT_COLOR, BF_ONE_MINUS_CONSTANT_COLOR,
 BF_CONSTANT_ALPHA, BF_ONE_MINUS_CONSTANT_ALPHA) = range(15)

# Which faces are discarded, by the sign of the polygon's area in storage coordinates.
CULL_NONE, CULL_FRONT, CULL_BACK, CULL_ALL = range(4)

# Colour write mask bits.
WRITE_R, WRITE_G, WRITE_B, WRITE_A = 1, 2, 4, 8

# Logic ops are their own truth table: bit 0 is the result where source and destination
# bits are (1, 1), bit 1 where (1, 0), bit 2 (0, 1), bit 3 (0, 0). GL's GL_CLEAR..GL_SET
# are numbered this way, so a façade may pass (enum - GL_CLEAR). LOGIC_OFF: blending path.
LOGIC_OFF = -1
LOGIC_COPY = 3
