/*
** shape.h: the shape of a closed, nearly spherical surface as spherical
** harmonics of its radius (the fluctuation spectrum of a quasi-spherical
** vesicle, Milner & Safran 1987). Reads positions and faces of a mesh,
** writes into the caller's arrays; keeps nothing, prints nothing.
**
** Real orthonormal harmonics without the Condon-Shortley phase, with the
** associated Legendre functions of GSL (gsl_sf_legendre_array_e,
** GSL_SF_LEGENDRE_SPHARM, csphase +1):
**   Y_l0 = P~_l0(cos t),
**   Y_lm = sqrt 2 P~_lm(cos t) cos(m p),    m > 0,
**   Y_l-m = sqrt 2 P~_lm(cos t) sin(m p),   m > 0,
** P~_lm = sqrt((2l + 1)/(4 pi) (l - m)!/(l + m)!) P_l^m, so that the
** integral of Y_lm Y_l'm' over the unit sphere is 1 when (l, m) = (l',
** m'), else 0. Coefficient (l, m) sits at index l^2 + l + m (0 ..
** (lmax + 1)^2 - 1). With those, Y_1,1 = sqrt(3/4pi) x / r and
** Y_2,0 = sqrt(5/16pi) (3 z^2 - r^2) / r^2.
*/
#ifndef TT_SHAPE_H
#define TT_SHAPE_H

#include "mesh.h"

/* TT_SHAPE_LMAX and tt_shape_info: the public header */

/*
** Spherical-harmonic coefficients of u = r / R - 1, r the distance of a
** vertex from the centre, for l = 0 .. lmax:
**   a_lm = sum_v w_v u_v Y_lm(direction of v from the centre),
** w_v = a third of the signed solid angles of its faces seen from the
** centre (each face's from Van Oosterom & Strackee's formula; they sum
** to 4 pi). This is the lumped quadrature of the integral of u Y_lm over
** the sphere of directions: exact for the constant, accurate for
** harmonics whose wavelength spans several vertices. A face seen from
** inside (a fold at the mesh scale, which thermal meshes have now and
** then: the hinge rule allows 120 degrees between neighbouring normals)
** counts with its negative solid angle, so the directions it covers are
** counted once in all (info->nback counts such faces). The surface must
** wind exactly once around its centre (signed solid angles summing to 4
** pi within 1e-6 relative), else TT_EGEOM (the radius is no function of
** direction), with info filled.
**
** a: (lmax + 1)^2 doubles (caller's); info may be NULL. TT_EINVAL unless
** 0 <= lmax <= TT_SHAPE_LMAX and the volume is positive, TT_EGSL if a
** Legendre evaluation fails, TT_ENOMEM.
*/
int tt_shape_modes(const tt_mesh *m, int lmax, double *a, tt_shape_info *info);

/*
** Angular power per mode: p[l] = (1 / (2l + 1)) sum_m a_lm^2 for l = 0
** .. lmax (the estimate of <|u_lm|^2> from one shape), from the
** coefficients of tt_shape_modes.
*/
void tt_shape_power(const double *a, int lmax, double *p);

#endif
