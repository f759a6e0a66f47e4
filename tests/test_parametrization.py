"""Chapter 11: parametrization — bijectivity, reproduction, distortion identities, cuts, bad input."""
import numpy as np
import pytest

from geomlab import data, meshgen
from geomlab import parametrization as P
from geomlab.ddg import face_areas
from geomlab.accel import numba_available
from geomlab.mesh import boundary_loops, edges, euler_characteristic

HEMI = data.load("hemisphere")
DISK = data.load("disk")


def jittered_disk(seed=0, amp=0.006):
    """A planar disk with randomly moved interior vertices (still a valid embedding)."""
    V, F = meshgen.disk(6, 24)
    rng = np.random.default_rng(seed)
    inner = np.linalg.norm(V[:, :2], axis=1) < 0.99
    V = V.copy()
    V[inner, :2] += amp * rng.normal(size=(inner.sum(), 2))
    assert not P.flipped(F, V[:, :2]).any()
    return V, F


def similarity_residual(X, UV):
    """Max distance between UV and the best complex-affine (similarity) image of X."""
    Z = X[:, 0] + 1j * X[:, 1]
    W = UV[:, 0] + 1j * UV[:, 1]
    A = np.c_[Z, np.ones_like(Z)]
    coef = np.linalg.lstsq(A, W, rcond=None)[0]
    return np.abs(A @ coef - W).max()


# ----------------------------------------------------------------------------- fixed boundary

@pytest.mark.parametrize("weights", P.WEIGHTS)
@pytest.mark.parametrize("mesh", ["disk", "hemisphere", "bumpy_cap"])
def test_tutte_is_bijective_on_disks(weights, mesh):
    if mesh == "bumpy_cap":
        V, F = meshgen.bumpy_sphere(3)
        keep = np.all(V[F][:, :, 2] > 0.2, axis=1)
        F = F[keep]
        used = np.unique(F)
        remap = np.full(V.shape[0], -1)
        remap[used] = np.arange(used.size)
        V, F = V[used], remap[F]
    else:
        V, F = data.load(mesh)
    UV = P.tutte(V, F, weights=weights)
    assert P.flipped(F, UV).sum() == 0
    assert P.is_bijective(F, UV)
    loop = P.boundary_loop(F)
    np.testing.assert_allclose(np.linalg.norm(UV[loop], axis=1), 1.0, atol=1e-14)


def test_tutte_interior_vertices_are_weighted_averages():
    V, F = HEMI
    for w in P.WEIGHTS:
        UV = P.tutte(V, F, weights=w)
        W = P.parametrization_weights(V, F, kind=w)
        interior = np.setdiff1d(np.arange(V.shape[0]), P.boundary_loop(F))
        assert np.abs((W @ UV)[interior]).max() < 1e-10


def test_square_boundary_has_four_corners_and_is_bijective():
    V, F = HEMI
    UV = P.tutte(V, F, boundary="square")
    loop = P.boundary_loop(F)
    B = UV[loop]
    assert np.all(np.isclose(np.abs(B).max(axis=1), 1.0))        # on the square's perimeter
    for c in ([1, -1], [1, 1], [-1, 1], [-1, -1]):
        assert np.min(np.linalg.norm(B - c, axis=1)) < 1e-14
    assert P.is_bijective(F, UV)


def test_chord_spacing_matches_arc_fractions():
    V, F = HEMI
    V = V * [2.0, 1.0, 1.0]                                        # uneven boundary edges
    loop = P.boundary_loop(F)
    B = P.map_boundary(V, loop, shape="circle", spacing="chord")
    seg = np.linalg.norm(V[np.roll(loop, -1)] - V[loop], axis=1)
    ang = np.mod(np.arctan2(B[:, 1], B[:, 0]), 2 * np.pi)
    np.testing.assert_allclose(np.diff(ang), 2 * np.pi * seg[:-1] / seg.sum(), atol=1e-12)
    U = P.map_boundary(V, loop, spacing="uniform")
    np.testing.assert_allclose(np.diff(np.unwrap(np.arctan2(U[:, 1], U[:, 0]))), 2 * np.pi / loop.size)


def test_planar_mesh_reproduced_by_harmonic_and_mean_value_not_uniform():
    V, F = jittered_disk()
    B = V[P.boundary_loop(F), :2]
    for w in ("cotan", "mean_value"):                              # linear precision
        assert np.abs(P.tutte(V, F, boundary=B, weights=w) - V[:, :2]).max() < 1e-10
    assert np.abs(P.tutte(V, F, boundary=B, weights="uniform") - V[:, :2]).max() > 1e-3


def test_cotan_weights_negative_and_flip_on_obtuse_mesh():
    V, F = P.obtuse_disk()
    W = P.parametrization_weights(V, F, kind="cotan").tocoo()
    assert (W.data[W.row != W.col] < 0).sum() > 10
    assert P.flipped(F, P.harmonic(V, F)).sum() > 0
    assert not P.is_bijective(F, P.harmonic(V, F))
    for w in ("uniform", "mean_value"):
        UV = P.tutte(V, F, weights=w)
        assert P.flipped(F, UV).sum() == 0 and P.is_bijective(F, UV)


def test_mean_value_weights_against_explicit_formula():
    V, F = jittered_disk(seed=3, amp=0.01)
    V = V.copy()
    V[:, 2] = 0.3 * V[:, 0] ** 2
    W = P.parametrization_weights(V, F, kind="mean_value").toarray()
    i = 0                                                          # the centre, a full fan
    off = W[i].copy()
    off[i] = 0
    assert np.all(off[off != 0] > 0) and abs(W[i].sum()) < 1e-12
    for j in np.flatnonzero(off):
        faces = F[np.any(F == i, axis=1) & np.any(F == j, axis=1)]
        expect = 0.0
        for f in faces:
            k = [x for x in f if x not in (i, j)][0]
            a, b = V[j] - V[i], V[k] - V[i]
            ang = np.arccos(a @ b / np.linalg.norm(a) / np.linalg.norm(b))
            expect += np.tan(ang / 2)
        assert abs(off[j] - expect / np.linalg.norm(V[j] - V[i])) < 1e-12


# ----------------------------------------------------------------------------- free boundary

def test_lscm_and_spectral_reproduce_planar_mesh_up_to_similarity():
    V, F = jittered_disk(seed=1)
    assert similarity_residual(V, P.lscm(V, F)) < 1e-10
    assert similarity_residual(V, P.spectral_conformal(V, F)) < 1e-10


def test_lscm_pins_exactly_and_beats_tutte_on_angle_distortion():
    V, F = HEMI
    UV = P.lscm(V, F, pinned=[0, 16], pinned_uv=[[0, 0], [2, 0]])
    np.testing.assert_array_equal(UV[[0, 16]], [[0, 0], [2, 0]])
    A = face_areas(V, F)
    mean = {}
    for name, X in [("lscm", UV), ("spectral", P.spectral_conformal(V, F)), ("tutte", P.tutte(V, F))]:
        assert P.is_bijective(F, X), name
        mean[name] = np.sum(A * P.distortion(V, F, X, kind="conformal")) / A.sum()
    assert mean["lscm"] < mean["tutte"] - 0.3 and mean["spectral"] < mean["tutte"] - 0.3
    assert mean["lscm"] < 1.1


def test_lscm_minimizes_the_conformal_energy():
    V, F = HEMI
    UV = P.lscm(V, F, pinned=[0, 16])
    E = P.conformal_energy(V, F, UV)
    rng = np.random.default_rng(0)
    for _ in range(5):                                             # perturb the free vertices
        D = rng.normal(size=UV.shape) * 1e-3
        D[[0, 16]] = 0
        assert P.conformal_energy(V, F, UV + D) > E


def test_conformal_energy_is_dirichlet_minus_area():
    V, F = HEMI
    rng = np.random.default_rng(4)
    UV = rng.normal(size=(V.shape[0], 2))
    G = P.jacobians(V, F, UV)                                      # gradients of u and v per face
    ED = 0.5 * np.sum(face_areas(V, F) * np.sum(G ** 2, axis=(1, 2)))
    A = P.uv_signed_areas(F, UV).sum()
    assert abs(P.conformal_energy(V, F, UV) - (ED - A)) < 1e-9 * ED
    Q = P.conformal_energy_matrix(V, F)
    assert abs(Q - Q.T).max() < 1e-14
    x = V[:, :2].T.ravel()
    Vd, Fd = DISK
    assert abs(Vd[:, :2].T.ravel() @ (P.conformal_energy_matrix(Vd, Fd) @ Vd[:, :2].T.ravel())) < 1e-12
    assert x.shape == (2 * V.shape[0],)


def test_the_hermitian_form_is_the_real_energy():
    """z^H H z = x^T Q x for z = u + iv, and Q is H's real form [[Re H, -Im H], [Im H, Re H]]."""
    import scipy.sparse as sp
    V, F = HEMI
    H, Q = P.conformal_energy_hermitian(V, F), P.conformal_energy_matrix(V, F)
    assert np.iscomplexobj(H.data) and abs(H - H.conj().T).max() == 0 and H.has_canonical_format
    R = sp.bmat([[H.real, -H.imag], [H.imag, H.real]], format="csr")
    assert abs(R - Q).max() == 0
    UV = np.random.default_rng(8).normal(size=(V.shape[0], 2))
    z, x = UV[:, 0] + 1j * UV[:, 1], UV.T.ravel()
    e = z.conj() @ (H @ z)
    assert abs(e.imag) <= 1e-12 * abs(e) and abs(e.real - x @ (Q @ x)) <= 1e-12 * abs(e)
    # the pattern: the diagonal and the mesh's edges, but for those of zero weight (right angles)
    assert H.nnz == np.count_nonzero(H.toarray()) and H.nnz <= V.shape[0] + 2 * len(edges(F))


def test_lscm_solves_the_real_pinned_system():
    """The complex solve gives the minimizer of the real 2n x 2n system Q_FF x_F = -Q_FP x_P."""
    import scipy.sparse.linalg as spla
    for (V, F), pinned, puv in [(HEMI, [0, 16], [[0.0, 0.0], [2.0, 0.0]]),
                                (jittered_disk(seed=3), [2, 9], [[1.0, -1.0], [0.5, 3.0]])]:
        n = V.shape[0]
        Q = P.conformal_energy_matrix(V, F).tocsr()
        fixed = np.r_[pinned, np.array(pinned) + n]
        free = np.setdiff1d(np.arange(2 * n), fixed)
        xp = np.r_[np.array(puv)[:, 0], np.array(puv)[:, 1]]
        x = np.zeros(2 * n)
        x[fixed] = xp
        x[free] = spla.spsolve(Q[free][:, free].tocsc(), -(Q[free][:, fixed] @ xp))
        UV = P.lscm(V, F, pinned=pinned, pinned_uv=puv)
        assert np.abs(UV - x.reshape(2, n).T).max() <= 1e-10 * np.abs(x).max()


@pytest.mark.skipif(not numba_available(), reason="numba not installed")
def test_the_pinned_hermitian_system_kernel_compiled_and_interpreted():
    """The kernel gives the same arrays interpreted and compiled; H_FF and -H_FP z_P are the blocks of
    the full H (with a right angle: a zero weight, left out of the pattern)."""
    from geomlab._triangle_geometry import face_geometry
    from geomlab.accel import compiled
    from geomlab.mesh import edge_map
    V, F = meshgen.disk(3, 8)                                  # a regular disk: some right angles
    E, fe = edge_map(F)
    keep = np.ones(V.shape[0], dtype=bool)
    keep[[0, 5]] = False
    z = np.zeros(V.shape[0], dtype=complex)
    z[[0, 5]] = [1.0 + 2.0j, -0.5j]
    number = np.full(keep.size, -1)
    number[keep] = np.arange(keep.sum())
    args = (face_geometry(V, F)[3], F, fe, E, number, int(keep.sum()), z)
    out_py, out_c = P._hermitian_system_arrays(*args), compiled(P._hermitian_system_arrays)(*args)
    for a, b in zip(out_py, out_c):
        assert np.array_equal(a, b)
    A, rhs = P._hermitian_system(V, F, E, fe, keep, z)
    full = P._hermitian_system(V, F, E, fe, np.ones(keep.size, dtype=bool), z)[0].toarray()
    np.testing.assert_array_equal(A.toarray(), full[keep][:, keep])
    np.testing.assert_allclose(rhs, -(full[keep][:, ~keep] @ z[~keep]), rtol=1e-14, atol=1e-14)
    assert A.has_canonical_format and A.nnz == np.count_nonzero(full[keep][:, keep])
    assert np.count_nonzero(full) < V.shape[0] + 2 * len(E)   # the disk has zero-weight edges


# ----------------------------------------------------------------------------- distortion

def test_singular_values_and_measures_of_an_affine_map():
    V, F = jittered_disk(seed=2)
    M = np.array([[2.0, 0.5], [-0.3, 1.2]])
    UV = V[:, :2] @ M.T
    s = np.linalg.svd(M, compute_uv=False)
    S = P.singular_values(V, F, UV)
    np.testing.assert_allclose(S, np.tile(s, (F.shape[0], 1)), atol=1e-12)
    J = P.jacobians(V, F, UV)                        # J = M R_f with R_f the rotation of the local frame
    np.testing.assert_allclose(J @ np.swapaxes(J, 1, 2), np.tile(M @ M.T, (F.shape[0], 1, 1)), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(J), np.linalg.det(M), rtol=1e-12)
    expected = {"conformal": s[0] / s[1], "area": s[0] * s[1], "isometric": max(s[0], 1 / s[1]),
                "stretch": np.sqrt((s[0] ** -2 + s[1] ** -2) / 2), "mips": s[0] / s[1] + s[1] / s[0],
                "dirichlet": s[0] ** 2 + s[1] ** 2 + s[0] ** -2 + s[1] ** -2}
    for kind, e in expected.items():
        np.testing.assert_allclose(P.distortion(V, F, UV, kind=kind, normalize=False), e, rtol=1e-12)
    np.testing.assert_allclose(P.distortion(V, F, UV, kind="area"), 1.0, rtol=1e-12)   # normalized


def test_isometry_has_no_distortion_and_jacobian_is_a_rotation():
    V, F = HEMI
    Vd, Fd = DISK
    R = np.array([[0.6, -0.8], [0.8, 0.6]])
    UV = Vd[:, :2] @ R.T + 3.0
    for kind, ideal in [("conformal", 1), ("area", 1), ("isometric", 1), ("stretch", 1), ("mips", 2), ("dirichlet", 4)]:
        np.testing.assert_allclose(P.distortion(Vd, Fd, UV, kind=kind, normalize=False), ideal, rtol=1e-12)
    J = P.jacobians(Vd, Fd, UV)
    np.testing.assert_allclose(J @ np.swapaxes(J, 1, 2), np.tile(np.eye(2), (Fd.shape[0], 1, 1)), atol=1e-12)
    np.testing.assert_allclose(np.linalg.det(J), 1.0, rtol=1e-12)
    # the notes' first fundamental form I = (J J^T)^{-1}: eigenvalues 1/sigma^2
    UV = P.tutte(V, F)
    J = P.jacobians(V, F, UV)
    I = np.linalg.inv(J @ np.swapaxes(J, 1, 2))
    E, Fm, G = I[:, 0, 0], I[:, 0, 1], I[:, 1, 1]
    lam = 0.5 * ((E + G)[:, None] + np.c_[1, -1] * np.sqrt(4 * Fm ** 2 + (E - G) ** 2)[:, None])
    np.testing.assert_allclose(np.sqrt(lam), 1 / P.singular_values(V, F, UV)[:, ::-1], rtol=1e-9)


def test_flips_degenerate_triangles_and_inf():
    V, F = DISK
    UV = V[:, :2].copy()
    assert P.flipped(F, UV).sum() == 0
    assert P.flipped(F, UV * [1, -1]).all()
    assert np.all(np.linalg.det(P.jacobians(V, F, UV * [1, -1])) < 0)
    UV2 = UV.copy()
    UV2[0] = UV2[1]                                               # collapses the fan triangles at vertex 0
    D = P.distortion(V, F, UV2, kind="conformal", normalize=False)
    assert np.isinf(D).sum() >= 1 and not np.isnan(D).any()
    assert not P.is_bijective(F, UV2)
    UV3 = UV.copy()
    UV3[0] = [5.0, 0.0]                                           # interior vertex thrown outside: flips
    assert P.flipped(F, UV3).any() and not P.is_bijective(F, UV3)


def test_is_bijective_detects_boundary_self_overlap():
    # a strip wound 1.5 times around the origin: every triangle positive, but the image overlaps itself
    n = 24
    t = np.linspace(0, 3 * np.pi, n)
    V = np.c_[np.r_[t, t], np.r_[np.zeros(n), 0.3 * np.ones(n)], np.zeros(2 * n)]
    i = np.arange(n - 1)
    F = np.r_[np.c_[i, i + 1, n + i + 1], np.c_[i, n + i + 1, n + i]]
    rho = 1.0 - V[:, 1] + 0.01 * V[:, 0]
    UV = np.c_[rho * np.cos(V[:, 0]), rho * np.sin(V[:, 0])]
    assert P.is_bijective(F, V[:, :2])                            # the flat strip itself is fine
    assert not P.flipped(F, UV).any()
    assert not P.is_bijective(F, UV)


# ----------------------------------------------------------------------------- cuts

@pytest.mark.parametrize("name", ["torus", "icosphere", "cube"])
def test_cut_to_disk_gives_a_disk(name):
    V, F = data.load(name)
    Vc, Fc, parent = P.cut_to_disk(V, F)
    assert euler_characteristic(Fc) == 1 and len(boundary_loops(Fc)) == 1
    np.testing.assert_array_equal(Vc, V[parent])
    np.testing.assert_array_equal(parent[Fc], F)                  # the same faces
    S = P.seam_edges(Fc, parent)
    assert S.shape[0] == 2 * P.cut_graph(V, F).shape[0]
    UV = P.tutte(Vc, Fc)
    assert P.is_bijective(Fc, UV)
    assert not P.flipped(Fc, P.lscm(Vc, Fc)).any()


def test_cut_graph_sizes():
    V, F = data.load("torus")
    E = P.cut_graph(V, F)
    deg = np.bincount(E.ravel())
    assert np.all(deg[deg > 0] >= 2)                              # pruned: no dangling branch
    assert np.count_nonzero(deg) - E.shape[0] == 1 - 2 * 1        # a graph with 2g = 2 independent loops
    V2, F2 = meshgen.genus2(6)
    Vc, Fc, parent = P.cut_to_disk(V2, F2)
    assert euler_characteristic(Fc) == 1 and len(boundary_loops(Fc)) == 1


def test_cut_along_a_path_duplicates_interior_path_vertices():
    V, F = data.load("icosphere")
    from scipy.sparse.csgraph import shortest_path
    from geomlab.mesh import edges
    E = edges(F)
    import scipy.sparse as sp
    G = sp.coo_matrix((np.ones(len(E)), (E[:, 0], E[:, 1])), shape=(len(V),) * 2)
    _, pred = shortest_path(G, directed=False, indices=0, return_predecessors=True)
    path = [int(np.argmin(V[:, 2]))]
    while path[-1] != 0:
        path.append(int(pred[path[-1]]))
    Vc, Fc, parent = P.cut_mesh(V, F, np.c_[path[:-1], path[1:]])
    assert Vc.shape[0] == V.shape[0] + len(path) - 2
    assert len(boundary_loops(Fc)) == 1 and euler_characteristic(Fc) == 1


# ----------------------------------------------------------------------------- bad input

def test_bad_input_raises_clear_errors():
    V, F = data.load("icosphere")
    with pytest.raises(ValueError, match="disk"):
        P.tutte(V, F)
    with pytest.raises(ValueError, match="non-manifold"):
        P.tutte(*data.load("defect_nonmanifold_edge"))
    Vh, Fh = HEMI
    with pytest.raises(ValueError, match="weights"):
        P.tutte(Vh, Fh, weights="harmonic")
    with pytest.raises(ValueError, match="boundary"):
        P.tutte(Vh, Fh, boundary="triangle")
    with pytest.raises(ValueError, match="boundary"):
        P.tutte(Vh, Fh, boundary=np.zeros((3, 2)))
    with pytest.raises(ValueError, match="pinned"):
        P.lscm(Vh, Fh, pinned=[3, 3])
    with pytest.raises(ValueError, match="out of range"):
        P.lscm(Vh, Fh, pinned=[0, 10**6])
    with pytest.raises(ValueError, match="pinned_uv"):
        P.lscm(Vh, Fh, pinned=[0, 1], pinned_uv=[[0, 0], [0, 0]])
    with pytest.raises(ValueError, match="UV"):
        P.distortion(Vh, Fh, np.zeros((3, 2)))
    with pytest.raises(ValueError, match="kind"):
        P.distortion(Vh, Fh, P.tutte(Vh, Fh), kind="angle")
    with pytest.raises(ValueError, match="NaN"):
        P.jacobians(Vh, Fh, np.full((Vh.shape[0], 2), np.nan))
    assert P.cut_graph(Vh, Fh).shape == (0, 2)                   # a disk needs no cut
    with pytest.raises(ValueError, match="not an edge"):
        P.cut_mesh(V, F, [[0, V.shape[0] - 1]] if not np.any(np.all(np.sort(F[:, :2], 1) == [0, V.shape[0] - 1], 1))
                   else [[0, 0]])
    with pytest.raises(ValueError, match="out of range"):
        P.uv_signed_areas(Fh, np.zeros((3, 2)))


# ----------------------------------------------------------------------------- exercise checkers

def test_ch11_checkers_pass_reference_fail_wrong_todo_stub():
    from geomlab.exercises import ch11

    def stub(*args):
        raise NotImplementedError

    for check in (ch11.check_count_flips, ch11.check_triangle_singular_values,
                  ch11.check_conformal_distortion, ch11.check_uniform_tutte):
        r = check(stub)
        assert not r and not r.implemented and str(r).startswith("TODO")
    assert ch11.check_count_flips(lambda F, UV: int(P.flipped(F, UV).sum()))
    assert not ch11.check_count_flips(lambda F, UV: int((P.uv_signed_areas(F, UV) > 0).sum()))
    ref_sv = lambda p, uv: P.singular_values(p, np.array([[0, 1, 2]]), uv)[0]
    assert ch11.check_triangle_singular_values(ref_sv)
    assert not ch11.check_triangle_singular_values(lambda p, uv: ref_sv(p, uv) ** 2)     # eigenvalues of I
    assert ch11.check_conformal_distortion(lambda V, F, UV: P.distortion(V, F, UV, kind="conformal"))
    r = ch11.check_conformal_distortion(lambda V, F, UV: P.distortion(V, F, UV, kind="mips"))
    assert not r and r.implemented and str(r).startswith("FAIL")
    assert ch11.check_uniform_tutte(lambda V, F, loop, B: P.tutte(V, F, boundary=B))
    assert not ch11.check_uniform_tutte(lambda V, F, loop, B: P.tutte(V, F, boundary=B, weights="cotan"))


def test_harmonic_and_lscm_match_libigl():
    igl = pytest.importorskip("igl")
    from geomlab.meshgen import hemisphere
    from geomlab.parametrization import _farthest_boundary_pair, boundary_loop, harmonic, lscm, map_boundary
    V, F = hemisphere(40, 12)
    loop = boundary_loop(F)
    np.testing.assert_allclose(harmonic(V, F), igl.harmonic(V, F, loop, map_boundary(V, loop), 1), atol=1e-12)
    p = np.array(_farthest_boundary_pair(V, loop))
    bc = np.array([[0.0, 0.0], [np.linalg.norm(V[p[1]] - V[p[0]]), 0.0]])
    np.testing.assert_allclose(lscm(V, F), igl.lscm(V, F, p, bc)[0], atol=1e-10)


def _glue_vertices(V, F, i, j):
    """Vertex ``j`` merged into ``i`` (then dropped, so every vertex stays referenced): a pinched vertex."""
    F = np.where(F == j, i, F)
    F = np.where(F > j, F - 1, F)
    return np.delete(V, j, axis=0), F


def _pinched_meshes():
    Vd, Fd = meshgen.disk(4, 12)                      # 49 vertices, boundary loop 37..48
    Vs, Fs = meshgen.icosphere(1)
    yield "disk, two boundary vertices glued", _glue_vertices(Vd, Fd, 37, 43)
    yield "disk, two interior vertices glued", _glue_vertices(Vd, Fd, 14, 20)
    yield "disk, a boundary and an interior vertex glued", _glue_vertices(Vd, Fd, 37, 20)
    yield "sphere, two vertices glued", _glue_vertices(Vs, Fs, 0, 3)                   # antipodal
    V2, F2 = np.vstack([Vd, Vd + [3.0, 0, 0]]), np.vstack([Fd, Fd + 49])
    yield "two disks touching at a boundary vertex", _glue_vertices(V2, F2, 37, 49 + 43)
    V3, F3 = np.vstack([Vd, Vs + [3.0, 0, 0]]), np.vstack([Fd, Fs + 49])
    yield "disk and sphere touching at a vertex", _glue_vertices(V3, F3, 37, 49)


@pytest.mark.parametrize("fn", [P.tutte, P.harmonic, P.lscm, P.spectral_conformal])
def test_pinched_vertex_refused_as_non_manifold(fn):
    # the disk check tests only the edges directly; a pinched vertex must still be refused, with
    # check_manifold's message (chi = 1 with one boundary loop cannot hold with a pinched vertex)
    from geomlab.mesh import nonmanifold_vertices
    for what, (V, F) in _pinched_meshes():
        assert nonmanifold_vertices(F).size == 1, what
        with pytest.raises(ValueError, match=r"non-manifold vertex/vertices \[\d+\].*make_manifold"):
            fn(V, F)
