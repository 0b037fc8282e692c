/* The test list: every entry is a ctest of the same name (one per line). */
TT_TEST(mesh_tetra_topology)
TT_TEST(mesh_rejects_open)
TT_TEST(mesh_flip_topology)
