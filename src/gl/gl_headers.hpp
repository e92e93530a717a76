// The Khronos and OSMesa headers, included the same way everywhere in gl/.
// GL_GLEXT_PROTOTYPES makes glext.h declare the entry points we export
// beyond GL 1.1 (glDrawRangeElements, glActiveTexture, …).
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
#include <GL/osmesa_candela.h>

// Candela's own entry points (docs/extensions.md), exported as the GL ones
// are and handed out by OSMesaGetProcAddress.
extern "C" GLAPI void GLAPIENTRY OSMesaSetNoContextCallbackCANDELA(void (*callback)(void));
