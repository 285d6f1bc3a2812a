"""Objects: mesh validation, mass properties against analytic formulas and scipy's ConvexHull,
surface sampling, the OBJ reader and the embedded examples."""

from __future__ import annotations

import pathlib
import pickle

import numpy as np
import pytest
from scipy.spatial import ConvexHull

import graspcore as gc
from graspcore import examples
from graspcore._obj import read_obj

DATA = pathlib.Path(__file__).with_name("data")
MESHES = sorted(p.name for p in DATA.glob("random_*.obj")) + ["duck_vhacd.obj"]


def box(h, c=(0.0, 0.0, 0.0)):
    """Vertices and outward triangles of an axis-aligned box (independent of the library)."""
    h, c = np.asarray(h, float), np.asarray(c, float)
    v = np.array([[(i >> k) & 1 for k in range(3)] for i in range(8)], float) * 2 - 1
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    f = [t for q in quads for t in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])]
    return v * h + c, np.array(f)


def test_box_mass_properties_are_analytic():
    h, c = np.array([0.5, 0.3, 0.2]), np.array([1.0, -2.0, 3.0])
    obj = gc.Object(*box(h, c))
    vol = 8 * h.prod()
    assert obj.volume == pytest.approx(vol, rel=1e-12)
    np.testing.assert_allclose(obj.center_of_mass, c, atol=1e-12)
    want = vol / 3 * np.diag([h[1] ** 2 + h[2] ** 2, h[0] ** 2 + h[2] ** 2, h[0] ** 2 + h[1] ** 2])
    np.testing.assert_allclose(obj.inertia, want, atol=1e-12)
    assert obj.characteristic_length == pytest.approx(np.linalg.norm(h))
    assert obj.exact and not obj.flipped
    assert obj.area == pytest.approx(8 * (h[0] * h[1] + h[1] * h[2] + h[0] * h[2]))


def inertia_by_divergence(v: np.ndarray, f: np.ndarray) -> np.ndarray:
    """Independent: the inertia about the centre of mass of an outward mesh, from the second
    moments of the signed tetrahedra (centroid, face) and the parallel-axis theorem."""
    o = v.mean(axis=0)
    p, q, r = (v[f[:, k]] - o for k in range(3))
    vol = np.einsum("ij,ij->i", p, np.cross(q, r)) / 6
    com = o + (vol[:, None] * (p + q + r) / 4).sum(axis=0) / vol.sum()
    s = p + q + r
    second = sum(np.einsum("i,ij,ik->jk", vol, x, x) for x in (p, q, r, s)) / 20
    shift = com - o
    central = second - vol.sum() * np.outer(shift, shift)
    return np.trace(central) * np.eye(3) - central


def test_inertia_is_in_the_mesh_axes(rng):
    """The tensor in the mesh's own axes (parry's reconstruction had the principal moments in
    the wrong axes: the cylinder's axial moment on x, the turned box unturned, l_block's
    product of inertia 0)."""
    for name in examples.names():
        obj = examples.object(name)
        want = inertia_by_divergence(obj.vertices, obj.faces)
        np.testing.assert_allclose(obj.inertia, want, rtol=0, atol=1e-9 * np.abs(want).max())
    cylinder = examples.object("cylinder").inertia
    assert cylinder[2, 2] < cylinder[0, 0] == pytest.approx(cylinder[1, 1])
    h = np.array([0.5, 0.3, 0.2])
    v, f = box(h)
    angle = np.radians(30)
    turn = np.array(
        [[np.cos(angle), -np.sin(angle), 0], [np.sin(angle), np.cos(angle), 0], [0, 0, 1]]
    )
    turned = gc.Object(v @ turn.T + [1e3, 0, 0], f)
    body = (
        8
        * h.prod()
        / 3
        * np.diag([h[1] ** 2 + h[2] ** 2, h[0] ** 2 + h[2] ** 2, h[0] ** 2 + h[1] ** 2])
    )
    np.testing.assert_allclose(turned.inertia, turn @ body @ turn.T, atol=1e-12)
    for _ in range(5):
        pts = rng.normal(size=(40, 3)) @ rng.normal(size=(3, 3)) + rng.normal(size=3) * 10
        hull = gc.Object(pts, np.zeros((0, 3), int), pieces="hull")
        want = inertia_by_divergence(hull.vertices, hull.faces)
        np.testing.assert_allclose(hull.inertia, want, rtol=0, atol=1e-10 * np.abs(want).max())


def test_a_small_mesh_far_from_the_origin_is_a_solid():
    """Zero volume is judged against the mesh's size, not its distance from the origin: a
    2 x 1.2 x 0.8 mm box 20 m away (or a unit-sized one 2e4 away) was "zero volume"."""
    for h, c in [((1e-3, 0.6e-3, 0.4e-3), (20.0, -20.0, 5.0)), ((1.0, 0.6, 0.4), (2e4, 0, 0))]:
        obj = gc.Object(*box(h, c))
        assert obj.volume == pytest.approx(8 * np.prod(h), rel=1e-9)
        np.testing.assert_allclose(obj.center_of_mass, c, rtol=1e-12)


@pytest.mark.parametrize("s", [1e-25, 1e25])
def test_mass_properties_scale_within_the_coordinate_range(s):
    """Volume, centre, inertia (fifth power of the size) and length scale with the mesh up
    to 1e±25; beyond 1e±30 the mesh is rejected, naming `vertices`. At 1e-100 the centre of
    mass had come out 0 and at 1e100 NaN (the inertia over- or underflowed)."""
    h, c = np.array([0.5, 0.3, 0.2]), np.array([1.0, -2.0, 3.0])
    unit, scaled = gc.Object(*box(h, c)), gc.Object(*(x * s for x in box(h, c)[:1]), box(h)[1])
    np.testing.assert_allclose(scaled.center_of_mass, unit.center_of_mass * s, rtol=1e-12)
    assert scaled.volume == pytest.approx(unit.volume * s**3, rel=1e-12)
    big = np.abs(unit.inertia).max() * s**5
    np.testing.assert_allclose(scaled.inertia, unit.inertia * s**5, rtol=1e-12, atol=1e-12 * big)
    assert scaled.characteristic_length == pytest.approx(unit.characteristic_length * s)
    for far in (1e-100, 1e-31, 1e31, 1e100):
        for pieces in ("single", "union", "hull"):  # "hull" said "needs at least 4 vertices"
            with pytest.raises(
                ValueError, match="^vertices: (piece 0: )?the mesh's size .* rescale"
            ):
                gc.Object(box(h, c)[0] * far, box(h)[1], pieces=pieces)


def test_inward_mesh_is_flipped():
    v, f = box([1, 2, 3])
    obj = gc.Object(v, f[:, ::-1])
    assert obj.flipped and obj.volume == pytest.approx(48.0)
    pts, nrm = obj.sample_surface(200, seed=3)
    # inward normals point towards the centre for a box
    assert np.all(np.einsum("ij,ij->i", nrm, -pts) > 0)


@pytest.mark.parametrize("name", ["box", "skinny_box", "tetrahedron", "cylinder"])
def test_convex_examples_match_scipy_hull(name):
    obj = examples.object(name)
    hull = ConvexHull(obj.vertices)
    assert obj.volume == pytest.approx(hull.volume, rel=1e-9)
    assert obj.area == pytest.approx(hull.area, rel=1e-9)


def test_nonconvex_examples():
    lb = examples.object("l_block")
    assert lb.volume == pytest.approx(4 * 0.02**3)
    np.testing.assert_allclose(lb.center_of_mass, [0.025, 0.015, 0.01], atol=1e-12)
    torus = examples.object("torus")
    # a faceted torus is a little smaller than 2 pi^2 R r^2
    exact = 2 * np.pi**2 * 0.04 * 0.012**2
    assert 0.9 * exact < torus.volume < exact
    np.testing.assert_allclose(torus.center_of_mass, 0, atol=1e-12)
    assert sorted(examples.names()) == [
        "box",
        "cylinder",
        "l_block",
        "skinny_box",
        "tetrahedron",
        "torus",
    ]
    with pytest.raises(ValueError, match="name"):
        examples.object("teapot")
    assert examples.primitive("box").kind == "box"  # the analytic API stays
    assert examples.polygon("square").shape[1] == 2


def test_samples_are_seeded_on_the_surface_and_area_weighted():
    v, f = box([1.0, 2.0, 3.0])
    obj = gc.Object(v, f)
    p1, n1 = obj.sample_surface(4000, seed=5)
    p2, _ = obj.sample_surface(4000, seed=5)
    np.testing.assert_array_equal(p1, p2)
    assert not np.array_equal(p1, obj.sample_surface(4000, seed=6)[0])
    on = np.isclose(np.abs(p1), [1.0, 2.0, 3.0], atol=1e-12)
    assert np.all(on.any(axis=1))
    np.testing.assert_allclose(np.linalg.norm(n1, axis=1), 1.0)
    axis = on.argmax(axis=1)
    # face areas: x-faces 2*3, y-faces 1*3, z-faces 1*2 (relative 6 : 3 : 2)
    frac = np.bincount(axis, minlength=3) / len(axis)
    np.testing.assert_allclose(frac, np.array([6, 3, 2]) / 11, atol=0.03)


def test_validation_names_the_argument():
    v, f = box([1, 1, 1])
    with pytest.raises(ValueError, match="faces.*not closed"):
        gc.Object(v, f[:-1])
    bad = f.copy()
    bad[0] = bad[0][::-1]
    with pytest.raises(ValueError, match="faces"):
        gc.Object(v, bad)
    for pieces in ("single", "union", "hull"):  # the hull reads only the vertices
        with pytest.raises(ValueError, match="faces: vertex index 8 outside"):
            gc.Object(v, np.where(f == 0, 8, f), pieces=pieces)
        with pytest.raises(ValueError, match="faces: vertex index -1 outside"):
            gc.Object(v, np.where(f == 0, -1, f), pieces=pieces)
    with pytest.raises(ValueError, match="vertices.*NaN"):
        gc.Object(np.where(v == v[0], np.nan, v), f)
    with pytest.raises(ValueError, match="vertices"):
        gc.Object(v[:3], [[0, 1, 2]])
    with pytest.raises(ValueError, match="faces"):
        gc.Object(v, f.astype(float) + 0.5)
    with pytest.raises(ValueError, match="faces"):
        gc.Object(v, f[:, :2])
    with pytest.raises(ValueError, match="pieces"):
        gc.Object(v, f, pieces="glue")
    flat = v.copy()
    flat[:, 2] = 0.0
    with pytest.raises(ValueError, match="faces"):
        gc.Object(flat, f)
    two = np.vstack([v, v + 5]), np.vstack([f, f + 8])
    with pytest.raises(ValueError, match="faces.*2 separate closed pieces"):
        gc.Object(*two)
    with pytest.raises(ValueError, match="n"):
        gc.Object(v, f).sample_surface(0)


def test_obj_reader(tmp_path):
    path = tmp_path / "quad_cube.obj"
    v, _ = box([1, 1, 1])
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    lines = ["# cube with quads", "o cube"] + [f"v {a} {b} {c}" for a, b, c in v]
    lines += ["vt 0 0", "vn 0 0 1"]
    lines += ["f " + " ".join(f"{i + 1}/1/1" for i in q) for q in quads[:3]]
    lines += ["f " + " ".join(str(i - 8) for i in q) for q in quads[3:]]  # relative indices
    path.write_text("\n".join(lines) + "\n")
    rv, rf = read_obj(path)
    assert rv.shape == (8, 3) and rf.shape == (12, 3)
    obj = gc.Object.from_obj(path)
    assert obj.volume == pytest.approx(8.0)
    with pytest.raises(ValueError, match="path"):
        gc.Object.from_obj(tmp_path / "missing.obj")
    (tmp_path / "bad.obj").write_text("v 0 0 0\nf 1 2 x\n")
    with pytest.raises(ValueError, match="path"):
        read_obj(tmp_path / "bad.obj")
    # An index beyond int64 was an OverflowError (and a traceback from `graspcore synth`).
    (tmp_path / "huge.obj").write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 99999999999999999999\n")
    with pytest.raises(ValueError, match="path: .*huge.obj:4: face index 9+ is out of range"):
        read_obj(tmp_path / "huge.obj")


def test_fixture_cube_is_a_unit_cube():
    obj = gc.Object.from_obj(DATA / "cube.obj")
    assert obj.volume == pytest.approx(1.0)
    np.testing.assert_allclose(obj.center_of_mass, 0, atol=1e-12)
    np.testing.assert_allclose(obj.inertia, np.eye(3) / 6, atol=1e-12)


@pytest.mark.parametrize("name", MESHES)
def test_fixture_meshes_are_unions_of_convex_pieces(name):
    with pytest.raises(ValueError, match="separate closed pieces"):
        gc.Object.from_obj(DATA / name)
    obj = gc.Object.from_obj(DATA / name, pieces="union")
    assert not obj.exact
    hulls = [ConvexHull(v) for v, _ in obj.pieces]
    for (v, f), h in zip(obj.pieces, hulls):
        # each piece is convex: its exact volume is its hull's (scipy oracle)
        assert gc.Object(v, f).volume == pytest.approx(h.volume, rel=1e-9)
    pieces_volume = sum(h.volume for h in hulls)
    assert obj.volume <= pieces_volume * 1.02
    # Monte Carlo oracle of the union's volume and centre of mass (scipy hull equations)
    rng = np.random.default_rng(1)
    lo, hi = obj.vertices.min(axis=0), obj.vertices.max(axis=0)
    q = rng.uniform(lo, hi, size=(30000, 3))
    inside = np.zeros(len(q), bool)
    for h in hulls:
        inside |= np.all(q @ h.equations[:, :3].T + h.equations[:, 3] <= 0, axis=1)
    mc_vol = inside.mean() * np.prod(hi - lo)
    assert obj.volume == pytest.approx(mc_vol, rel=0.05)
    mc_com = q[inside].mean(axis=0)
    assert np.linalg.norm(obj.center_of_mass - mc_com) < 0.03 * obj.characteristic_length
    # samples lie on a piece's boundary and inside no other piece
    pts, nrm = obj.sample_surface(300, seed=2)
    off = np.stack([np.max(pts @ h.equations[:, :3].T + h.equations[:, 3], axis=1) for h in hulls])
    scale = obj.characteristic_length
    assert np.all(np.min(np.abs(off), axis=0) < 1e-6 * scale)
    assert np.all(np.max(off, axis=0) > -1e-6 * scale)
    np.testing.assert_allclose(np.linalg.norm(nrm, axis=1), 1.0)


def test_union_mass_properties_of_small_pieces_far_away_and_of_pieces_the_grid_misses():
    """The union's columns took z moments in absolute coordinates ((z1² - z0²) / 2 at
    z = -216): two overlapping slabs 3e-7 wide and 1e-9 thick had their centre 1.1e-3 off in
    z (8.5 off at 2e-13 thick). And two plates thinner than the grid's cells, which no column
    meets, had volume 0 and the origin for a centre; they are now the pieces' sum (exact for
    disjoint pieces)."""
    c = np.array([148.5, -607.7, -216.49])
    for t in (1e-9, 1e-6):
        h = np.array([1e-7, 1e-7, t / 2])
        a, b = box(h, c + h), box(h, c + h + [1e-7, 0, 0])
        u = gc.Object(np.vstack([a[0], b[0]]), np.vstack([a[1], b[1] + 8]), pieces="union")
        assert u.volume == pytest.approx(3e-7 * 2e-7 * t, rel=1e-9)
        np.testing.assert_allclose(
            u.center_of_mass, c + [1.5e-7, 1e-7, t / 2], rtol=0, atol=t * 1e-6
        )
    h = np.array([5e-5, 0.5, 0.5])
    a, b = box(h, h), box(h, h + [1.0, 0, 0])
    u = gc.Object(np.vstack([a[0], b[0]]), np.vstack([a[1], b[1] + 8]), pieces="union")
    assert u.volume == pytest.approx(2e-4, rel=1e-12)
    np.testing.assert_allclose(u.center_of_mass, [0.5 + 5e-5, 0.5, 0.5], atol=1e-12)
    single = gc.Object(*box(h, h))
    shift = (0.5**2) * single.volume  # each plate's centre 0.5 from the common one along x
    want = 2 * single.inertia + 2 * shift * np.diag([0.0, 1.0, 1.0])
    np.testing.assert_allclose(u.inertia, want, rtol=1e-10, atol=1e-18)


def test_union_samples_cover_faces_that_pieces_share_in_one_plane():
    """Two boxes overlapping along x, their side faces in the same four planes: the union's
    boundary (the box [0, 1.5] x [0, 1]², area 8) is sampled uniformly by area, the strips
    where both pieces' faces lie included (they got no samples: each piece's were "on" the
    other); two identical cubes are sampled as one (it raised); two boxes touching face to
    face get no samples on the shared, interior face."""
    va, fa = box([0.5, 0.5, 0.5], [0.5, 0.5, 0.5])
    vb, fb = box([0.5, 0.5, 0.5], [1.0, 0.5, 0.5])
    overlapping = gc.Object(np.vstack([va, vb]), np.vstack([fa, fb + 8]), pieces="union")
    pts, nrm = overlapping.sample_surface(16000, seed=3)
    on_sides = (np.abs(pts[:, 1:] - 0.5) > 0.5 - 1e-9).any(axis=1)
    strip = on_sides & (pts[:, 0] > 0.5) & (pts[:, 0] < 1.0)
    expected = 16000 * 4 * 0.5 / 8  # four strips of 0.5 out of 8
    assert abs(strip.sum() - expected) < 5 * np.sqrt(expected), strip.sum()
    ends = np.abs(pts[:, 0] - 0.75) > 0.75 - 1e-9  # the faces x = 0 and x = 1.5, area 2
    assert abs(ends.sum() - 4000) < 5 * np.sqrt(4000)
    assert not ((np.abs(pts[:, 0] - 0.5) < 1e-9) | (np.abs(pts[:, 0] - 1.0) < 1e-9)).any()
    np.testing.assert_allclose(np.linalg.norm(nrm, axis=1), 1.0)
    twice = gc.Object(np.vstack([va, va]), np.vstack([fa, fa + 8]), pieces="union")
    p2, n2 = twice.sample_surface(3000, seed=1)
    assert np.allclose(np.abs(p2 - 0.5).max(axis=1), 0.5)  # on the cube's surface
    single = gc.Object(va, fa).sample_surface(3000, seed=1)
    assert np.histogram(np.argmax(np.abs(p2 - 0.5), axis=1), 3)[0] == pytest.approx(
        np.histogram(np.argmax(np.abs(single[0] - 0.5), axis=1), 3)[0], rel=0.15
    )
    vc, fc = box([0.5, 0.5, 0.5], [1.5, 0.5, 0.5])
    touching = gc.Object(np.vstack([va, vc]), np.vstack([fa, fc + 8]), pieces="union")
    p3, _ = touching.sample_surface(4000, seed=2)
    assert not (np.abs(p3[:, 0] - 1.0) < 1e-9).any()  # the face x = 1 is inside the union


def test_hull_mode_and_pickle():
    obj = gc.Object.from_obj(DATA / "duck_vhacd.obj", pieces="hull")
    hull = ConvexHull(read_obj(DATA / "duck_vhacd.obj")[0])
    assert obj.volume == pytest.approx(hull.volume, rel=1e-9)
    again = pickle.loads(pickle.dumps(obj))
    assert again.volume == obj.volume
    assert "Object(" in repr(again)
    # The pickle is the mesh given, whatever the caller writes into its arrays afterwards.
    v, f = box([1.0, 2.0, 3.0])
    obj = gc.Object(v, f)
    v *= 2
    f[:] = f[:, ::-1]
    again = pickle.loads(pickle.dumps(obj))
    assert again.volume == obj.volume == pytest.approx(48.0) and not again.flipped


def test_from_trimesh():
    trimesh = pytest.importorskip("trimesh")
    mesh = trimesh.creation.box(extents=(2.0, 1.0, 0.5))
    obj = gc.Object.from_trimesh(mesh)
    assert obj.volume == pytest.approx(1.0)
    np.testing.assert_allclose(obj.inertia, mesh.moment_inertia, atol=1e-12)


def test_garbage_meshes_raise_value_errors_only():
    from hypothesis import given
    from hypothesis import strategies as st

    @given(
        st.integers(0, 12),
        st.lists(st.tuples(*[st.integers(-2, 13)] * 3), max_size=30),
        st.sampled_from([1.0, 1e-300, 1e300]),
        st.sampled_from(["single", "union", "hull"]),
    )
    def check(nv, faces, scale, pieces):
        rng = np.random.default_rng(nv + len(faces))
        v = rng.normal(size=(nv, 3)) * scale
        f = np.array(faces, dtype=np.int64).reshape(-1, 3)
        try:
            obj = gc.Object(v, f, pieces=pieces)
        except ValueError:
            return
        assert obj.volume > 0
        pts, nrm = obj.sample_surface(5)
        assert np.all(np.isfinite(pts))

    check()


def test_sample_count_is_bounded():
    obj = examples.object("box")
    with pytest.raises(ValueError, match="n"):
        obj.sample_surface(10**12)
    with pytest.raises(ValueError, match="n"):
        obj.antipodal_pairs(10**12)
    with pytest.raises(ValueError, match="n"):
        obj.sample_surface(10**30)


def test_obj_files_with_a_byte_order_mark_and_seeds_beyond_64_bits(tmp_path):
    """A byte-order mark hid the first vertex (every face then named the next one: a
    different solid, or "index 7 outside 0..7"); a seed of 2**64 drew the samples of 0."""
    v, f = box([1.0, 2.0, 3.0])
    text = "".join(f"v {a} {b} {c}\n" for a, b, c in v) + "".join(
        f"f {a + 1} {b + 1} {c + 1}\n" for a, b, c in f
    )
    (tmp_path / "bom.obj").write_text("\ufeff" + text, encoding="utf-8")
    assert gc.Object.from_obj(tmp_path / "bom.obj").volume == pytest.approx(48.0)
    obj = gc.Object(v, f)
    with pytest.raises(ValueError, match=r"^seed: must be below 2\*\*64"):
        obj.sample_surface(10, seed=2**64)
    with pytest.raises(ValueError, match=r"^seed: must be below 2\*\*64"):
        gc.qst.steinitz(np.eye(3), seed=2**64)
    with pytest.raises(ValueError, match="^faces: vertex index 8 outside 0 to 7"):
        gc.Object(v, np.vstack([f, [[0, 1, 8]]]))
