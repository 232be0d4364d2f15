#!/bin/bash
# fn-solve --vtp, read back by VTK's own reader (Debian's python3-vtk9: vtkXMLPolyDataReader):
# a clipped and a periodic network, HiAg, against the solution's per-fibre file (--fibres). The
# clipped network: a point per node at its deformed position, a line per fibre with its stretch
# and force, the reference positions and the boundary flags. The periodic one: every fibre
# present, each crossing fibre cut into pieces that lie in the deformed cell and add up to its
# deformed length.
# Usage: vtk.sh BIN_DIR
set -u
BIN=$1
W=$(mktemp -d)
trap 'rm -rf "$W"' EXIT
cd "$W" || exit 1
PY=/usr/bin/python3  # (Debian's, with python3-vtk9: pipeline/install-deps.sh test)
"$PY" -c 'import vtk' 2>/dev/null || { echo "FAIL: $PY cannot import vtk (python3-vtk9: pipeline/install-deps.sh test)"; exit 1; }
"$BIN/fn-generate" --seed 3 --density 20 --points p.pts --output raw.net && "$BIN/fn-prestretch" --input raw.net --stretch 1.5 --output rve.net &&
"$BIN/fn-generate" --seed 3 --density 40 --periodic 1.5 --points pp.pts --output praw.net && "$BIN/fn-prestretch" --input praw.net --stretch 1.5 --output per.net || exit 1
for n in rve per; do
  "$BIN/fn-solve" --network $n.net --G 720 --output $n.sol --fibres $n.fib --vtp $n.vtp || { echo "FAIL: the solve of $n.net"; exit 1; }
done
"$PY" - rve per <<'EOF'
import sys, math, vtk
def np_of(a):  # a VTK array as a list: numbers, or tuples of its components (no numpy)
    n = a.GetNumberOfComponents()
    return [a.GetValue(i) if n == 1 else a.GetTuple(i) for i in range(a.GetNumberOfTuples())]
fails = 0
def fail(what):
    global fails
    fails += 1
    print("FAIL:", what)
def field(sol, key):
    for line in open(sol):
        if line.split()[:1] == [key]:
            return float(line.split()[1])
def fibres(path):  # the per-fibre table, by column name
    rows = [l.rstrip("\n").split("\t") for l in open(path) if not l.startswith("#") and l.strip()]
    head = rows[0]
    return [dict(zip(head, r)) for r in rows[1:]]
for name in sys.argv[1:]:
    r = vtk.vtkXMLPolyDataReader()
    r.SetFileName(name + ".vtp")
    r.Update()
    pd = r.GetOutput()
    if r.GetErrorCode() != 0 or pd.GetNumberOfPoints() == 0:
        fail(name + ".vtp: VTK read nothing")
        continue
    side = field(name + ".sol", "side_um")
    lam = [field(name + ".sol", k) for k in ("lambda1", "lambda2", "lambda3")]
    fib = fibres(name + ".fib")
    cd, pdata = pd.GetCellData(), pd.GetPointData()
    ids, stretch, force = np_of(cd.GetArray("fibre")), np_of(cd.GetArray("stretch")), np_of(cd.GetArray("force_N"))
    rest, comp = np_of(cd.GetArray("rest_length_um")), np_of(cd.GetArray("compressed"))
    pts, ref, disp, bnd = np_of(pd.GetPoints().GetData()), np_of(pdata.GetArray("reference")), np_of(pdata.GetArray("displacement")), np_of(pdata.GetArray("boundary"))
    if sorted(set(ids)) != list(range(len(fib))):
        fail("%s: the lines' fibres are not every fibre once or more" % name)
    for k in range(pd.GetNumberOfCells()):
        f = fib[int(ids[k])]
        if abs(stretch[k] - float(f["stretch"])) > 1e-12 * abs(float(f["stretch"])) or abs(force[k] - float(f["force_N"])) > 1e-12 * abs(float(f["force_N"])) + 1e-30:
            fail("%s: line %d (fibre %d): stretch %r force %r against %s %s" % (name, k, ids[k], stretch[k], force[k], f["stretch"], f["force_N"]))
            break
        if comp[k] != (1 if float(f["stretch"]) < 1 else 0):
            fail("%s: line %d's compressed flag" % (name, k))
            break
    if max(abs(p[i] - q[i] - d[i]) for p, q, d in zip(pts, ref, disp) for i in range(3)) > 1e-9 * side:
        fail("%s: points are not reference + displacement" % name)
    if name == "rve":
        if pd.GetNumberOfCells() != len(fib):
            fail("rve: %d lines for %d fibres" % (pd.GetNumberOfCells(), len(fib)))
        for k in range(pd.GetNumberOfCells()):  # the ends at the deformed and reference coordinates, um
            f, c = fib[int(ids[k])], pd.GetCell(k)
            a, b = c.GetPointId(0), c.GetPointId(1)
            for end, cols in ((a, ("xa", "ya", "za")), (b, ("xb", "yb", "zb"))):
                if max(abs(pts[end][i] - side * float(f[cols[i]])) for i in range(3)) > 1e-9 * side:
                    fail("rve: line %d's end %d is not the fibre's node" % (k, end))
                    break
            ref_len = math.dist(ref[a], ref[b])
            if abs(ref_len - rest[k]) > 1e-9 * side:
                fail("rve: line %d's rest length %r against its reference ends' distance %r" % (k, rest[k], ref_len))
                break
        boundary_nodes = sum(1 for v in bnd if v == 1)
        faces = sum(1 for l in open("rve.net") if not l.startswith("#") and len(l.split()) == 5 and l.split()[4] != "0")
        if boundary_nodes != faces:
            fail("rve: %d boundary points for %d face nodes" % (boundary_nodes, faces))
    else:
        L = [side * l for l in lam]  # the deformed cell's sides, um
        # Each cut lies on a face of the deformed cell (the nodes themselves, x = F X + w, may lie
        # a fluctuation beyond it).
        off = [min(abs(abs(p[i]) - L[i] / 2) for i in range(3)) for p, b in zip(pts, bnd) if b == 2]
        if not off or max(off) > 1e-9 * side:
            fail("per: %s" % ("no cut points" if not off else "a cut point %g um off the cell's faces" % max(off)))
        pieces = {}
        for k in range(pd.GetNumberOfCells()):
            c = pd.GetCell(k)
            pieces.setdefault(int(ids[k]), 0.0)
            pieces[int(ids[k])] += math.dist(pts[c.GetPointId(0)], pts[c.GetPointId(1)])
        cut = 0
        for i, f in enumerate(fib):
            length = side * math.dist([float(f[c]) for c in ("xa", "ya", "za")], [float(f[c]) for c in ("xb", "yb", "zb")])
            if abs(pieces[i] - length) > 1e-9 * side:
                fail("per: fibre %d's pieces add up to %r um, its length %r" % (i, pieces[i], length))
                break
        if pd.GetNumberOfCells() <= len(fib):
            fail("per: no crossing fibre was cut (%d lines, %d fibres)" % (pd.GetNumberOfCells(), len(fib)))
print("vtk: %s read back; %d failed" % (", ".join(n + ".vtp" for n in sys.argv[1:]), fails))
sys.exit(1 if fails else 0)
EOF
