// A core file that breaks the rule: it includes OpenGL. CoreCannotIncludeOpenGL builds
// it with core's flags and passes only if the compiler refuses ("poisoned").
#include <GL/gl.h>
#include <GL/osmesa.h>
