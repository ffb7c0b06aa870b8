"""A GLUT program for the real-window tests: it logs every callback it gets (with
glutGetModifiers, glutGetMenu and glutGetWindow where GLUT defines them) to the file named
by PROBE_LOG, one line each, and fills its window with the colour its menu chose.

Keys that do something besides being logged: r posts five redisplays in one callback, t
retitles the window, f asks for full screen, w reshapes to 200x150, c changes the menu's
first entry to "Yellow", x removes its second entry, d detaches the menu from the right
button, k toggles glutIgnoreKeyRepeat, Escape exits with status 0.
"""
import os
import sys

from glemu import *

LOG = open(os.environ.get("PROBE_LOG", "probe.log"), "w", buffering=1)
COLOURS = {1: (1, 0, 0), 2: (0, 1, 0), 3: (0, 0, 1), 4: (1, 1, 1), 5: (1, 1, 0)}
colour = (0.0, 0.0, 0.0)
main_menu = 0


def log(*words):
    LOG.write(" ".join(str(w) for w in words) + "\n")


def display():
    w, h = glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT)
    glClearColor(*colour, 0.0)
    glClear(GL_COLOR_BUFFER_BIT)
    # A white pixel at GL window (1, 1): two rows above the window's bottom edge.
    glBegin(GL_POINTS)
    glColor3f(1, 1, 1)
    glVertex2f(1.5, 1.5)
    glEnd()
    log("display", w, h)
    glutSwapBuffers()


def reshape(w, h):
    glViewport(0, 0, w, h)
    glMatrixMode(GL_PROJECTION)
    glLoadIdentity()
    gluOrtho2D(0, w, 0, h)
    glMatrixMode(GL_MODELVIEW)
    log("reshape", w, h)


def keyboard(key, x, y):
    log("key", key.hex(), x, y, "mods", glutGetModifiers())
    if key == b"\x1b":
        sys.exit(0)
    elif key == b"r":
        for _ in range(5):
            glutPostRedisplay()
    elif key == b"t":
        glutSetWindowTitle("Probe Renamed")
    elif key == b"f":
        glutFullScreen()
    elif key == b"w":
        glutReshapeWindow(200, 150)
    elif key == b"c":
        glutSetMenu(main_menu)
        glutChangeToMenuEntry(1, "Yellow", 5)
    elif key == b"x":
        glutSetMenu(main_menu)
        glutRemoveMenuItem(2)
    elif key == b"k":
        glutIgnoreKeyRepeat(1 - glutDeviceGet(GLUT_DEVICE_IGNORE_KEY_REPEAT))
    elif key == b"d":
        glutSetMenu(main_menu)
        glutDetachMenu(GLUT_RIGHT_BUTTON)


def keyboard_up(key, x, y):
    log("keyup", key.hex(), x, y)


def special(key, x, y):
    log("special", key, x, y, "mods", glutGetModifiers())


def special_up(key, x, y):
    log("specialup", key, x, y)


def mouse(button, state, x, y):
    log("mouse", button, state, x, y, "mods", glutGetModifiers())


def motion(x, y):
    log("motion", x, y)


def passive(x, y):
    log("passive", x, y)


def entry(state):
    log("entry", state)


def visibility(vis):
    log("visible", vis)


def choose(value):
    global colour
    log("menu", value, "menu", glutGetMenu(), "window", glutGetWindow())
    colour = COLOURS[value]
    glutPostRedisplay()


def menu_status(status, x, y):
    log("menustatus", status)


def timer(value):
    log("timer", value, "elapsed", glutGet(GLUT_ELAPSED_TIME))


def main():
    global main_menu
    glutInit(sys.argv)
    glutInitDisplayMode(GLUT_RGB | GLUT_DOUBLE)
    glutInitWindowSize(320, 240)
    glutCreateWindow("Probe")
    glutDisplayFunc(display)
    glutReshapeFunc(reshape)
    glutKeyboardFunc(keyboard)
    glutKeyboardUpFunc(keyboard_up)
    glutSpecialFunc(special)
    glutSpecialUpFunc(special_up)
    glutMouseFunc(mouse)
    glutMotionFunc(motion)
    glutPassiveMotionFunc(passive)
    glutEntryFunc(entry)
    glutVisibilityFunc(visibility)
    glutMenuStatusFunc(menu_status)
    more = glutCreateMenu(choose)
    glutAddMenuEntry("Blue", 3)
    glutAddMenuEntry("White", 4)
    main_menu = glutCreateMenu(choose)
    glutAddMenuEntry("Red", 1)
    glutAddMenuEntry("Green", 2)
    glutAddSubMenu("More", more)
    glutAttachMenu(GLUT_RIGHT_BUTTON)
    log("timer-set elapsed", glutGet(GLUT_ELAPSED_TIME))
    glutTimerFunc(300, timer, 7)
    glutMainLoop()


if __name__ == "__main__":
    main()
