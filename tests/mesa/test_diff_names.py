"""Names from glGenTextures and glGenLists, and glIsList/glIsTexture on them, as Mesa gives
them: above the largest name ever used, deleted names not reused, generated list names
empty lists at once (GL 1.5 5.4), generated texture names objects only once bound."""
from oracle import requires_mesa, run_glemu, run_mesa


def scene(out):
    def run(g):
        a = [int(x) for x in g.glGenTextures(3)]
        g.glDeleteTextures(a[:2])
        b = int(g.glGenTextures(1))
        g.glBindTexture(g.GL_TEXTURE_2D, 10)
        c = [int(x) for x in g.glGenTextures(2)]
        is_tex = [bool(g.glIsTexture(t)) for t in (a[2], b, 10, c[0])]
        first = g.glGenLists(3)
        is_list = [bool(g.glIsList(first + k)) for k in range(4)]
        g.glDeleteLists(first, 3)
        again = g.glGenLists(2)
        g.glNewList(50, g.GL_COMPILE)
        g.glEndList()
        out.append((a, b, c, is_tex, first, is_list, again, g.glGenLists(1)))
    return run


@requires_mesa
def test_generated_names_match_mesa():
    mesa, ours = [], []
    run_mesa(scene(mesa))
    run_glemu(scene(ours))
    assert ours == mesa
