#!/usr/bin/python3
"""surface_vs_gmsh.py -- geode surface against Gmsh's quad surface mesher, model by model.

USAGE
  /usr/bin/python3 bench/surface_vs_gmsh.py GEODE [--models a,b,...] [--models-dir DIR] [--out DIR]
                                           [--timeout S] [--threads N]

For each model: `geode surface MODEL -o geode.vtu --json ...` (default size), then Gmsh 2D with
Mesh.Algorithm = 6 (Frontal-Delaunay) and Mesh.RecombineAll = 1 at a comparable quad count (the
element size starts at geode's base size H and is rescaled by sqrt(gmsh/geode quads) up to three
times, until the counts are within 5%). Both outputs are measured by /work/shared/tools/hexq.py
(the independent checker). Prints min and mean quad scaled Jacobian, quad and leftover-triangle
counts, the percentage of face-interior nodes of valence 4 (counted here from geode's .vtu, whose
owner_dim point array marks them; Gmsh's from its .msh, nodes on surface entities), wall times
and the time ratio geode/gmsh. Models with overlapping solids (OVERLAP below) get
`--overlap subtract`. Gmsh's time is the 2D generation only (the model already loaded); geode's is the whole
command (read, imprint, size, intervals, curves, faces, checks, write).
"""
import argparse, glob, json, os, subprocess, sys, time

HEXQ = ["/usr/bin/python3", "/work/shared/tools/hexq.py"]
DEFAULT_MODELS = "/work/shared/models"
OVERLAP = {"motor_assembly": "subtract", "box_sphere_imprint": "subtract"}


def model_file(d, name):
    for f in sorted(glob.glob(os.path.join(d, name + ".*"))):
        if not f.endswith(".md"):
            return f
    return None


def hexq(path):
    p = subprocess.run(HEXQ + [path, "--no-lattice"], capture_output=True, text=True)
    try:
        return json.loads(p.stdout).get("quads", {})
    except Exception:
        return {}


def valence4_vtu(path):
    """Percentage of nodes owned by a face (owner_dim 2) that are in exactly 4 quads."""
    import meshio
    m = meshio.read(path)
    od = m.point_data["owner_dim"]
    count = [0] * len(m.points)
    for q in m.cells_dict.get("quad", []):
        for n in q:
            count[n] += 1
    inner = [i for i in range(len(m.points)) if od[i] == 2]
    return 100.0 * sum(1 for i in inner if count[i] == 4) / max(len(inner), 1)


VALENCE_GMSH = r"""
import sys, gmsh
gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0); gmsh.open(sys.argv[1])
count = {}
for dim, tag in gmsh.model.getEntities(2):
    for t, tags, nodes in zip(*gmsh.model.mesh.getElements(dim, tag)):
        if t == 3:
            for n in nodes: count[n] = count.get(n, 0) + 1
inner = set()
for dim, tag in gmsh.model.getEntities(2):
    inner.update(gmsh.model.mesh.getNodes(dim, tag, includeBoundary=False)[0])
print(100.0 * sum(1 for n in inner if count.get(n, 0) == 4) / max(len(inner), 1))
gmsh.finalize()
"""


def valence4_gmsh(path):
    p = subprocess.run(["/usr/bin/python3", "-c", VALENCE_GMSH, path], capture_output=True, text=True)
    try:
        return float(p.stdout.strip().splitlines()[-1])
    except Exception:
        return None


GMSH_SCRIPT = r"""
import sys, time, gmsh
path, out, h = sys.argv[1], sys.argv[2], float(sys.argv[3])
gmsh.initialize(); gmsh.option.setNumber("General.Terminal", 0)
gmsh.model.occ.importShapes(path); gmsh.model.occ.synchronize()
gmsh.option.setNumber("Mesh.Algorithm", 6); gmsh.option.setNumber("Mesh.RecombineAll", 1)
gmsh.option.setNumber("Mesh.MeshSizeMax", h); gmsh.option.setNumber("Mesh.MeshSizeMin", 0.05 * h)
gmsh.option.setNumber("Mesh.MeshSizeFromCurvature", 14)
t0 = time.time(); gmsh.model.mesh.generate(2); t = time.time() - t0
gmsh.write(out); print(t); gmsh.finalize()
"""


def run_gmsh(path, out, h, timeout):
    p = subprocess.run(["/usr/bin/python3", "-c", GMSH_SCRIPT, path, out, str(h)],
                       capture_output=True, text=True, timeout=timeout)
    if p.returncode != 0:
        return None
    return float(p.stdout.strip().splitlines()[-1])


def bench_model(a, name):
    f = model_file(a.models_dir, name)
    if not f:
        return None
    go, gj = os.path.join(a.out, name + "_geode.vtu"), os.path.join(a.out, name + "_geode.json")
    t0 = time.time()
    try:
        extra = ["--overlap", OVERLAP[name]] if name in OVERLAP else []
        rc = subprocess.run([a.geode, "surface", f, "-o", go, "--json", gj, "--threads",
                             str(a.threads)] + extra, capture_output=True,
                            timeout=a.timeout).returncode
    except subprocess.TimeoutExpired:
        rc = "timeout"
    tg = time.time() - t0
    row = {"model": name, "geode_rc": rc, "geode_s": tg}
    if rc != 0:
        return row
    j = json.load(open(gj))
    row["geode"] = hexq(go)
    row["geode_v4"] = valence4_vtu(go)
    h = j["surface"]["base_size"]
    mo = os.path.join(a.out, name + "_gmsh.msh")
    try:
        tm = run_gmsh(f, mo, h, a.timeout)
        if tm is not None:
            n_geode = max(row["geode"].get("n", 1), 1)
            for _ in range(3):  # rescale towards geode's quad count
                q = hexq(mo)
                if not q.get("n") or abs(q["n"] / n_geode - 1) <= 0.05:
                    break
                h_last, h = h, h * (q["n"] / n_geode) ** 0.5
                tm = run_gmsh(f, mo, h, a.timeout)
                if tm is None:  # Gmsh failed at this size: back to the last one that worked
                    tm = run_gmsh(f, mo, h_last, a.timeout)
                    break
    except subprocess.TimeoutExpired:
        tm = None
    if tm is not None:
        row["gmsh"], row["gmsh_s"], row["gmsh_v4"] = hexq(mo), tm, valence4_gmsh(mo)
    return row


def fmt(v, k=".3f"):
    return "" if v is None else format(v, k)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("geode")
    ap.add_argument("--models", default="")
    ap.add_argument("--models-dir", default=DEFAULT_MODELS)
    ap.add_argument("--out", default="/tmp/surface_vs_gmsh")
    ap.add_argument("--timeout", type=int, default=300)
    ap.add_argument("--threads", type=int, default=1)
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    names = a.models.split(",") if a.models else sorted(
        os.path.splitext(os.path.basename(p))[0] for p in glob.glob(os.path.join(a.models_dir, "*"))
        if not p.endswith(".md"))
    print("| model | geode quads | geode min SJ | geode mean SJ | geode val-4 % | geode s "
          "| gmsh quads | gmsh tris | gmsh min SJ | gmsh mean SJ | gmsh val-4 % | gmsh s "
          "| time geode/gmsh |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for m in names:
        r = bench_model(a, m)
        if r is None:
            print(f"| {m} | missing |"); continue
        g, s = r.get("geode", {}), r.get("gmsh", {})
        ratio = r["geode_s"] / r["gmsh_s"] if r.get("gmsh_s") else None
        rc = "" if r["geode_rc"] == 0 else f"rc {r['geode_rc']}"
        print(f"| {m} | {g.get('n', rc)} | {fmt(g.get('min'))} | {fmt(g.get('mean'))} | "
              f"{fmt(r.get('geode_v4'), '.1f')} | {r['geode_s']:.2f} | {s.get('n', '')} | "
              f"{s.get('triangles_in_file', '')} | {fmt(s.get('min'))} | {fmt(s.get('mean'))} | "
              f"{fmt(r.get('gmsh_v4'), '.1f')} | {fmt(r.get('gmsh_s'), '.2f')} | "
              f"{fmt(ratio, '.2f')} |")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
