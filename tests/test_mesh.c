/*
** test_mesh.c: half-edge construction, the checker and the topological flip
** on small closed meshes whose counts are known exactly.
*/
#include "test.h"
#include "mesh.h"
#include "status.h"

#include <string.h>

/* octahedron with unit-ish edges scaled to length 1.2 */
static const int octa_f[] = {0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4,
                             2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5};
static void octa_x(double *x) {
  const double s = 1.2 / sqrt(2.0);
  const double p[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (int i = 0; i < 6; i++)
    for (int k = 0; k < 3; k++) x[3 * i + k] = s * p[i][k];
}

int test_mesh_tetra_topology(void) {
  const int f[] = {0, 2, 1, 0, 1, 3, 1, 2, 3, 2, 0, 3};
  const double x[] = {0, 0, 0, 1.2, 0, 0, 0.6, 1.0392, 0, 0.6, 0.3464, 0.9798};
  tt_mesh *m;
  ASSERT_OK(tt_mesh_new(4, x, 4, f, &m));
  ASSERT(m->ne == 6);
  for (int v = 0; v < 4; v++) ASSERT(m->deg[v] == 3);
  char msg[200];
  ASSERT_OK(tt_mesh_check(m, 1, msg, sizeof msg));
  int faces[12];
  tt_mesh_faces(m, faces);
  for (int i = 0; i < 4; i++) { /* each face comes back up to rotation */
    int ok = 0;
    for (int j = 0; j < 4; j++)
      for (int r = 0; r < 3; r++)
        ok |= faces[3 * i] == f[3 * j + r] && faces[3 * i + 1] == f[3 * j + (r + 1) % 3] &&
              faces[3 * i + 2] == f[3 * j + (r + 2) % 3];
    ASSERT(ok);
  }
  tt_mesh_free(m);
  return 0;
}

int test_mesh_rejects_open(void) {
  double x[18];
  octa_x(x);
  tt_mesh *m = NULL;
  /* drop two faces: open surface */
  ASSERT(tt_mesh_new(6, x, 6, octa_f, &m) == TT_ETOPO && m == NULL);
  int bad[24];
  memcpy(bad, octa_f, sizeof bad);
  int t = bad[1];
  bad[1] = bad[2];
  bad[2] = t; /* flip one face's orientation */
  ASSERT(tt_mesh_new(6, x, 8, bad, &m) == TT_ETOPO && m == NULL);
  ASSERT_OK(tt_mesh_new(6, x, 8, octa_f, &m));
  char msg[200];
  ASSERT_OK(tt_mesh_check(m, 1, msg, sizeof msg));
  m->x[0] = 5.0; /* stretch a tether */
  ASSERT(tt_mesh_check(m, 1, msg, sizeof msg) == TT_EGEOM);
  ASSERT(strstr(msg, "tether") != NULL);
  tt_mesh_free(m);
  return 0;
}

int test_mesh_flip_topology(void) {
  double x[18];
  octa_x(x);
  tt_mesh *m;
  ASSERT_OK(tt_mesh_new(6, x, 8, octa_f, &m));
  char msg[200];
  /* flip edge 0-2 (faces 0,2,4 and 2,0,5) into 4-5 */
  int h = tt_mesh_find_he(m, 0, 2);
  ASSERT(h >= 0);
  tt_mesh_flip(m, TT_EDGE(h));
  ASSERT_OK(tt_mesh_check(m, 0, msg, sizeof msg));
  ASSERT(tt_mesh_find_he(m, 0, 2) < 0 && tt_mesh_find_he(m, 4, 5) >= 0);
  ASSERT(m->deg[0] == 3 && m->deg[2] == 3 && m->deg[4] == 5 && m->deg[5] == 5);
  tt_mesh_flip(m, TT_EDGE(h)); /* flips back to 0-2 */
  ASSERT(tt_mesh_find_he(m, 0, 2) >= 0 && tt_mesh_find_he(m, 4, 5) < 0);
  ASSERT_OK(tt_mesh_check(m, 1, msg, sizeof msg));
  tt_mesh_free(m);
  return 0;
}
