"""GL lighting (being written): per-vertex colours from lights and materials.

`light_vertices(st, v, normals, colors, groups)` is called at each flush while
GL_LIGHTING is enabled. v are object-space positions (n, 4), normals (n, 3), colors the
current colours (n, 4); groups lists (start, end, mvp, modelview) runs of vertices drawn
under one matrix pair. It returns the per-vertex colours (n, 4), or (n, 8) with the back
colour in columns 4..7 when st.two_sided_color is set, or None to draw with the current
colours.
"""


def light_vertices(st, v, normals, colors, groups):
    return None
