/* Meshes the file-level unit tests share (t-moments, t-estimate-files). Header-only,
 * like tap.h. */
#ifndef SHCAP_MESHES_H
#define SHCAP_MESHES_H

#include "mesh.h"
#include "tap.h"

/* The ellipsoid of semi-axes 1.2, 1.0, 0.9 at the default height, degree p; NULL when
 * it cannot be built. */
TAP_UNUSED static shcap_mesh *ellipsoid_mesh(int p)
{
	struct shcap_mesh_spec spec;
	shcap_mesh *m = NULL;

	shcap_mesh_spec_default(&spec);
	spec.p = p;
	spec.shape = SHCAP_MESH_ELLIPSOID;
	spec.axes[0] = 1.2, spec.axes[1] = 1.0, spec.axes[2] = 0.9;
	return shcap_mesh_build(&spec, &m) ? NULL : m;
}

#endif
