/*
** render.h: pictures of a surface as PNG files, drawn with cairo. The
** triangles are projected orthographically from a fixed viewpoint,
** Lambert-shaded under a light from the viewer's upper left, and painted
** back to front (sorted by centroid depth; faces turned away from the
** viewer are skipped, which is exact for a closed surface). Colour is the
** activity (yellow active, blue inactive, as in the paper's figures) or
** a per-vertex scalar through the viridis map with a colour bar labelled
** with its range. Works on plain arrays, so the same call draws a live
** sim (s->m->x and tt_mesh_faces) or a frame read back from a .vtu.
*/
#ifndef TT_RENDER_H
#define TT_RENDER_H

#include <stddef.h>

#include "tentacle/tentacle.h"

/* TT_VIEW_* and tt_render_opts: the public header */

void tt_render_defaults(tt_render_opts *o);
/* the view called name ("front", "side", "top", "iso"), or -1 */
int tt_render_view(const char *name);
/* 1 if the kernel was built with cairo (else tt_render_png fails) */
int tt_render_available(void);

/*
** Draw nv vertices x (3 nv) and nf triangles faces (3 nf indices,
** counter-clockwise from outside) to a PNG at path. Colours: by scalar
** (nv values, may be NULL) if given, else by active (nv flags, may be
** NULL), else a uniform grey-blue. Front view looks along +y with z up,
** side along -x with z up, top down -z with y up, iso from azimuth 45
** degrees and elevation 30 degrees. White background. Returns TT_OK,
** TT_EINVAL (bad sizes or indices), TT_ENOMEM or TT_EIO with a message.
*/
int tt_render_png(int nv, const double *x, int nf, const int *faces, const double *scalar,
                  const unsigned char *active, const tt_render_opts *o, const char *path, char *msg,
                  size_t msglen);

#endif
