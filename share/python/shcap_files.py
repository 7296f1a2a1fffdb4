#!/usr/bin/env python3
"""shcap's files from Python (h5py and numpy; matplotlib for the plot).

The layout is shcap(5); this script shows it as a Python user sees it:

    shcap_files.py show RUN.h5 [MOMENTS.h5]   shapes, units and a few values
    shcap_files.py bodies FILE.h5             the bodies of /mesh, one line each
    shcap_files.py plot MOMENTS.h5 OUT.png    D-hat(t) and gamma(t) with matplotlib
    shcap_files.py mesh [-p P] [-u U] [--height H] [--axes A,B,C] OUT.h5
                                              a mesh file that shcap-step accepts

shcap writes its strings as fixed-length ASCII, which h5py returns as bytes (hence
text() below); it reads back whatever h5py writes (Python str: variable-length UTF-8).
"""
import argparse
import sys

import h5py
import numpy as np


def text(v):
    """A string attribute as str: shcap's fixed-length strings come back as bytes."""
    return v.decode() if isinstance(v, bytes) else str(v)


def index(n, m):
    """Position of the coefficient of Y_nm in a coefficient array (lib/sht.h)."""
    return n * n + n + m


# ---- reading the bodies of a mesh ----

def mesh_bodies(mesh):
    """The bodies of group /mesh (shcap(5)) as a list of dicts, body 1 first: centre
    (3,), radius, shape, axis, reference (the words of the string attributes) and
    position, reference_coef (3, ncoef): rows 3b, 3b+1, 3b+2 of /mesh/position and
    /mesh/reference. A file of one body (no /mesh@bodies, no /mesh/centre: every file
    older than several bodies) has its body at (0, height, 0)."""
    n = int(mesh.attrs.get("bodies", 1))
    nc = int(mesh.attrs["ncoef"])

    def words(name, default):
        if name not in mesh.attrs:
            return [default] * n
        v = text(mesh.attrs[name])
        return v.split(" ") if n > 1 else [v]

    if "centre" in mesh:
        centre, radius = mesh["centre"][:], mesh["body_radius"][:]
    else:
        centre = np.array([[0.0, float(mesh.attrs["height"]), 0.0]])
        radius = np.array([float(mesh.attrs["radius"])])
    pos = mesh["position"][:].reshape(n, 3, nc)
    ref = mesh["reference"][:].reshape(n, 3, nc)
    shape, axis, refs = words("shape", None), words("axis", "z"), words("reference_shape", None)
    return [dict(centre=centre[b], radius=float(radius[b]), shape=shape[b], axis=axis[b],
                 reference=refs[b], position=pos[b], reference_coef=ref[b])
            for b in range(n)]


def show_bodies(path):
    """One line per body: number (from 1), centre, radius, shape, axis, reference, and
    the mean of its position over the parameter sphere (c_00 / sqrt(4 pi))."""
    with h5py.File(path, "r") as f:
        for b, body in enumerate(mesh_bodies(f["/mesh"])):
            mean = body["position"][:, index(0, 0)] / np.sqrt(4 * np.pi)
            print(b + 1, *("%.12g" % v for v in body["centre"]), "%.12g" % body["radius"],
                  body["shape"], body["axis"], body["reference"],
                  *("%.12g" % v for v in mean))


# ---- reading a run and its moments ----

def show(run, moments=None):
    with h5py.File(run, "r") as f:
        mesh, scene, state = f["/mesh"], f["/scene"], f["/state"]
        p = int(mesh.attrs["degree"])
        t = state["t"][:]                  # (nt,)  output times
        x = state["x"][:]                  # (nt, 3N, (p+1)**2)  x, y, z of body after body
        print("degree", p)
        print("bodies", len(mesh_bodies(mesh)))
        print("ncoef", int(mesh.attrs["ncoef"]))
        print("law", text(scene.attrs["law"]))
        print("ca", float(scene.attrs["ca"]), text(scene.attrs["ca_units"]))
        print("t_shape", *t.shape)
        print("x_shape", *x.shape)
        print("t_units", text(state["t"].attrs["units"]))
        print("x_units", text(state["x"].attrs["units"]))
        print("complete", int(state.attrs["complete"]))
        # Y_00 = 1/sqrt(4 pi): c_00 sqrt(1/(4 pi)) is the mean of a component over the
        # parameter sphere, the centre of a sphere or an ellipsoid
        print("mean_y_last", x[-1, 1, index(0, 0)] / np.sqrt(4 * np.pi))
        print("t_last", t[-1])
    if moments:
        with h5py.File(moments, "r") as f:
            m = f["/moments"]
            print("d_hat_last", m["d_hat"][-1])
            print("centroid_shape", *m["centroid"].shape)   # (nt, 3)
            print("centroid_y_last", m["centroid"][-1, 1])
            print("stresslet_shape", *m["stresslet"].shape)  # (nt, 3, 3)
            print("d_hat_units", text(m["d_hat"].attrs["units"]))


# The suspension's datasets of /moments (several bodies, shcap(5)), one per state; every
# other dataset but t and gamma has a dimension of bodies after the first.
TOTALS = ("stresslet_total", "volume_total", "dN_total", "relative", "gap", "gap_pair")


def body_moments(moments, body):
    """The moments of body B (1..N) of a file of shcap-moments, as {name: array} with
    the output times first: centroid (nt, 3), stresslet (nt, 3, 3), d_hat (nt,), ... and
    their NAME_err; a file of one body (no /moments@bodies) is body 1. The suspension's
    totals (TOTALS) are left out: read them as m["stresslet_total"][:]."""
    with h5py.File(moments, "r") as f:
        m = f["/moments"]
        n = int(m.attrs.get("bodies", 1))
        if not 1 <= body <= n:
            raise ValueError("body %d: %s holds bodies 1 to %d" % (body, moments, n))
        out = {}
        for name, d in m.items():
            base = name[:-4] if name.endswith("_err") else name
            if not isinstance(d, h5py.Dataset) or base in TOTALS:
                continue
            per_state = n == 1 or name in ("t", "gamma")
            out[name] = d[:] if per_state else d[:, body - 1, ...]
        return out


def plot(moments, png):
    import matplotlib
    matplotlib.use("Agg")                  # no display needed
    import matplotlib.pyplot as plt

    with h5py.File(moments, "r") as f:
        m = f["/moments"]
        t, d_hat, gamma = m["t"][:], m["d_hat"][:], m["gamma"][:]
        t_units = text(m["t"].attrs["units"])
        omega = float(m.attrs["omega"])
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(t, d_hat, label=r"$\hat D$")
    ax.plot(t, 0.1 * gamma, "--", label=r"$0.1\,\dot\gamma/\dot\gamma_{max}$")
    ax.set_xlabel("t (%s)" % t_units)
    ax.set_title(r"$\Omega$ = %g" % omega)
    ax.legend()
    fig.tight_layout()
    fig.savefig(png, dpi=100)


# ---- building a mesh ----

def write_mesh(path, p=16, u=2, radius=1.0, height=2.0, axes=None):
    """The mesh of shcap-mesh -p P -u U --height H [--shape ellipsoid:A,B,C]: the
    ellipsoid x = (A sin t cos f, H + B sin t sin f, C cos t) (mesh.h), a shape of
    degree 1, so its coefficients are those of Y_1-1, Y_10 and Y_11 (and Y_00 for H);
    the reference shape is the sphere of the radius about the same centre."""
    a, b, c = axes or (radius, radius, radius)
    q, nc = u * p, (p + 1) ** 2
    k1 = np.sqrt(4 * np.pi / 3)            # Y_1m = sqrt(3/(4 pi)) (sin t sin f, cos t, sin t cos f)

    def shape(a, b, c):
        coef = np.zeros((3, nc))
        coef[0, index(1, 1)] = a * k1      # x = A sin t cos f
        coef[1, index(0, 0)] = height * np.sqrt(4 * np.pi)
        coef[1, index(1, -1)] = b * k1     # y = H + B sin t sin f
        coef[2, index(1, 0)] = c * k1      # z = C cos t
        return coef

    def grid(deg):
        # Gauss-Legendre nodes of cos t, ordered by increasing t: decreasing cos t
        x, w = np.polynomial.legendre.leggauss(deg + 1)
        return x[::-1].copy(), w[::-1].copy()

    with h5py.File(path, "w") as f:
        g = f.create_group("mesh")
        # h5py's own types: int64, float64, str as variable-length UTF-8
        for name, v in [("degree", p), ("upsample", u), ("fine_degree", q),
                        ("nlat", p + 1), ("nlon", 2 * p + 2), ("nlat_fine", q + 1),
                        ("nlon_fine", 2 * q + 2), ("ncoef", nc)]:
            g.attrs[name] = v
        g.attrs["radius"], g.attrs["radius_units"] = radius, "a"
        g.attrs["height"], g.attrs["height_units"] = height, "a"
        g.attrs["shape"] = "ellipsoid:%r,%r,%r" % (a, b, c) if axes else "sphere"
        g.attrs["reference_shape"] = "sphere"
        g.attrs["basis"] = "real orthonormal spherical harmonics Y_nm, no Condon-Shortley " \
                           "phase; coefficient of (n, m) at index n*n+n+m, -n <= m <= n; " \
                           "m < 0 is sin(|m| f)"
        for name, data, units in [("position", shape(a, b, c), "a"),
                                  ("reference", shape(radius, radius, radius), "a"),
                                  ("cos_theta", grid(p)[0], "1"), ("weights", grid(p)[1], "1"),
                                  ("cos_theta_fine", grid(q)[0], "1"),
                                  ("weights_fine", grid(q)[1], "1")]:
            g[name] = data
            g[name].attrs["units"] = units
        f.attrs["history"] = "shcap_files.py mesh -p %d -u %d -o %s" % (p, u, path)


def main(argv):
    ap = argparse.ArgumentParser(description="shcap's files from Python")
    sub = ap.add_subparsers(dest="cmd", required=True)
    s = sub.add_parser("show", help="shapes, units and a few values of a run")
    s.add_argument("run")
    s.add_argument("moments", nargs="?")
    s = sub.add_parser("bodies", help="the bodies of /mesh, one line each")
    s.add_argument("file")
    s = sub.add_parser("plot", help="D-hat(t) of a moments file, as PNG")
    s.add_argument("moments")
    s.add_argument("png")
    s = sub.add_parser("mesh", help="write a mesh file for shcap-step")
    s.add_argument("-p", type=int, default=16)
    s.add_argument("-u", type=int, default=2)
    s.add_argument("--height", type=float, default=2.0)
    s.add_argument("--axes", type=lambda v: tuple(float(a) for a in v.split(",")))
    s.add_argument("out")
    o = ap.parse_args(argv)
    if o.cmd == "show":
        show(o.run, o.moments)
    elif o.cmd == "bodies":
        show_bodies(o.file)
    elif o.cmd == "plot":
        plot(o.moments, o.png)
    else:
        write_mesh(o.out, o.p, o.u, height=o.height, axes=o.axes)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
