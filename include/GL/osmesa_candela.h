/* Candela's additions to the OSMesa API (docs/extensions.md). Plain C,
 * no dependencies: include it after <GL/osmesa.h>. */
#ifndef OSMESA_CANDELA_H
#define OSMESA_CANDELA_H

/* OSMesaCreateContextAttribs attribute: the number of samples per pixel of
 * the context's framebuffer (multisampling, GL 1.3 §3.2.1). 0 or 1 means
 * single-sampled (the default); 2 to 4 give 4 samples, 5 to 8 give 8; other
 * values make the call fail. The application's buffer receives the resolved
 * image (the average of the samples) after every glFinish, glFlush and
 * read-back. */
#define OSMESA_SAMPLES_CANDELA 0x4301

/* OSMesaCreateContextAttribs attribute: non-zero makes the framebuffer
 * sRGB-capable (EXT_framebuffer_sRGB): while the program enables
 * GL_FRAMEBUFFER_SRGB, colours are stored sRGB-encoded and blending works
 * in linear on the decoded destination. */
#define OSMESA_SRGB_CANDELA 0x4302

/* OSMesaCreateContextAttribs attribute: non-zero makes GL_DITHER (on by
 * default) dither colour writes to the buffer's bits with a 4x4 Bayer
 * matrix, as an OSMESA_RGB_565 display would want. Mesa never dithers, so
 * the default, 0, matches it. */
#define OSMESA_DITHER_CANDELA 0x4303

#endif
