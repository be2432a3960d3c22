/* The paper's modeling calls (docs/glsl-interface.md, "Host engines"), for embedding LightShop in a host
 * OpenGL program.
 *
 *   LiInit(my_get_proc_address);                   // the host's GL context is current
 *   int cam = LiCamera();
 *   float eye[3] = {0, 0, 3}, target[3] = {0, 0, 0}, fov = 40;
 *   LiAttributeCam(cam, "eye", eye, 3);
 *   LiAttributeCam(cam, "target", target, 3);
 *   LiAttributeCam(cam, "fov", &fov, 1);
 *   int lf = LiLightField("data/buddha.lsf");
 *   float at[3] = {0, 0, -1};
 *   LiAttributeLF(lf, "translate", at, 3);
 *   LiProgram(source_text);                          // a LightShop ray-shading program
 *   ... each frame: LiAttributeCam(...); LiDraw(x, y, w, h, depth);
 *
 * Camera attributes are the scene file's keys (docs/scene-format.md): position, lower_left,
 * right, up, lens_width, lens_height, focal_distance — or eye, target, up, fov, aperture,
 * focus_distance for the look-at form — plus "inverse_view_projection" (16 floats, column-major as
 * GL keeps them), which places the image plane on the host camera's near plane (set "position"
 * to the host's eye as well). Light-field attributes: transform (16, row-major as in scene
 * files), translate (3), rotate (3 or 4), scale (1 or 3), sampling (0 nearest, 1 quadralinear),
 * wrap (0 border, 1 clamp, 2 repeat). Programs name cameras and light fields by their ids, in
 * creation order. Translate, rotate and scale apply on top of the current transform (T · current);
 * transform replaces it.
 *
 * Every attribute takes effect at the next LiDraw, whenever it is set: before or after LiProgram,
 * before or after the first LiDraw. Cameras and transforms cost nothing to change; a changed
 * sampling or wrap (or a transform that becomes or stops being the identity) links the program
 * again on the next draw.
 *
 * Every call returns 0 (or an id) on success and -1 on failure; LiGetError() says why.
 * LiGetWarnings() holds what LiProgram and LiUniform accepted with a warning. */
#ifndef LIGHTSHOP_RUNTIME_LIGHTSHOP_H
#define LIGHTSHOP_RUNTIME_LIGHTSHOP_H

#ifdef __cplusplus
extern "C" {
#endif

typedef void (*LiProc)(void);
typedef LiProc (*LiGetProcAddress)(const char* name);

int LiInit(LiGetProcAddress get_proc_address);
void LiShutdown(void);

int LiCamera(void);
int LiAttributeCam(int camera, const char* attribute, const float* values, int count);
int LiLightField(const char* path);
int LiAttributeLF(int lightfield, const char* attribute, const float* values, int count);

/* Compiles a ray-shading program against the cameras and light fields created so far and loads
 * the light fields it uses. Diagnostics are in LiGetError(), in the compiler's format. Its imports
 * (`import "focus.lsl";`) are read as lsc reads them, the program named `<program>`: from the
 * working folder, then LIGHTSHOP_INCLUDE_PATH and the library (docs/language.md, "Imports"). */
int LiProgram(const char* source);
/* A uniform's values, checked as `lsrender --set` checks them (one check for every entry point):
 * -1 with the diagnostic in LiGetError() for a uniform the program lacks (R0101) or values it
 * cannot take (R0102: the wrong count, a non-finite value, an LtInt that is not an integer in
 * its range). */
int LiUniform(const char* name, const float* values, int count);
/* LiTime() for the next draws, and the scene's [[track]]s evaluated at it (docs/animation.md):
 * -1 with the diagnostic in LiGetError() when they make a camera impossible at that time (S0017). */
int LiSetTime(float seconds);
/* LiFrameIndex() and LiFrameCount() for the next draws (docs/language.md, "Progressive
 * refinement"): a host refines a program that reads them by drawing index 0 … count − 1 and
 * averaging (e.g. blending each draw with weight 1 / count). count is 1 to 4096 (R0107 in
 * LiGetError() otherwise), index 0 … count − 1; 0 and 1 until set. */
int LiSetFrame(int index, int count);

/* Draws the program into the framebuffer the host has bound, over the rectangle (x, y, width,
 * height) of its viewport (counted from the viewport's lower-left corner, wherever the viewport
 * starts), at normalised device depth `depth` (for the host's depth test). The program sees the
 * whole viewport as its output. */
int LiDraw(int x, int y, int width, int height, float depth);

/* Per-pixel occlusion (docs/embedding.md, "Per-pixel depth"): with `enable` 1, each LiDraw writes
 * every pixel's depth to the host's depth buffer (gl_FragDepth), so that the host's depth test
 * hides the light field's objects behind its polygons and its polygons behind them pixel by
 * pixel, not at one plane. The depth is the one the view camera's centre ray through the pixel
 * meets in the light fields the program samples that have depth (the nearest in front, as
 * `lsrender --aov depth` reads it), projected with the host's projection: the inverse of the
 * last "inverse_view_projection" given to the view camera, which must have one. Where the ray meets no depth
 * the pixel keeps LiDraw's `depth`. 0 (the default) turns it off. Turning it on or off writes the program
 * again at the next LiDraw. */
int LiDepthWrite(int enable);

const char* LiGetError(void);
/* The warnings of the last LiProgram or LiUniform call, in the compiler's format (one
 * `warning[CODE]: ...` each, as lsrender prints them), or "" when it had none. A call that
 * warns still succeeds: LiUniform of a uniform the program declares but never reads sets the
 * value, with R0101 saying that it changes nothing; LiProgram's are the compiler's (W0001 …). */
const char* LiGetWarnings(void);

#ifdef __cplusplus
}
#endif

#endif
