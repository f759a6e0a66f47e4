"""Chapter 8's core exercises: the instructor solutions pass, plausible wrong answers fail (with partial credit)."""

import numpy as np

from geomlab import ddg
from geomlab.exercises import ch08

from exercise_support import assert_caught, solution_module

S8 = solution_module(8)


def _corner_data(V, F):
    """Per face and corner: dot of the two edges, cot, the two squared edge lengths, the face area."""
    P = np.asarray(V, float)[F]
    a, b = np.roll(P, -1, 1) - P, np.roll(P, -2, 1) - P
    dot = np.einsum("fci,fci->fc", a, b)
    area = 0.5 * np.linalg.norm(np.cross(a[:, 0], b[:, 0]), axis=1)
    return dot, dot / (2 * area[:, None]), np.einsum("fci,fci->fc", a, a), np.einsum("fci,fci->fc", b, b), area


def _areas(V, F, *, rule="meyer", factor=8.0, own_cot=False):
    """Mixed areas with one thing changed (the knobs are the wrong answers)."""
    dot, cot, la2, lb2, area = _corner_data(V, F)
    if own_cot:                                  # cot of the angle at the corner itself, not the opposite ones
        vor = (la2 + lb2) * cot / factor
    else:
        vor = (la2 * np.roll(cot, -2, 1) + lb2 * np.roll(cot, -1, 1)) / factor
    obtuse = dot < 0
    face_obtuse = obtuse.any(axis=1)[:, None]
    if rule == "meyer":
        corner = np.where(face_obtuse, np.where(obtuse, area[:, None] / 2, area[:, None] / 4), vor)
    elif rule == "voronoi":
        corner = vor
    elif rule == "barycentric":
        corner = np.broadcast_to(area[:, None] / 3, vor.shape)
    elif rule == "swapped":                      # a quarter to the obtuse corner, half to the others
        corner = np.where(face_obtuse, np.where(obtuse, area[:, None] / 4, area[:, None] / 2), vor)
    elif rule == "per_corner":                   # only the obtuse corner is special-cased
        corner = np.where(obtuse, area[:, None] / 2, vor)
    return np.bincount(np.asarray(F).ravel(), weights=np.ravel(corner), minlength=len(V))


def test_mixed_voronoi_areas_solution_and_knobs():
    assert ch08.check_mixed_voronoi_areas(S8.my_mixed_voronoi_areas, hidden=True)
    assert ch08.check_mixed_voronoi_areas(lambda V, F: _areas(V, F), hidden=True)


def test_mixed_voronoi_areas_wrong_answers():
    chk = ch08.check_mixed_voronoi_areas
    r = assert_caught(chk(lambda V, F: _areas(V, F, rule="voronoi")), partial=True)        # forgot the obtuse rule
    assert "one obtuse triangle" in r.message and "Inputs: ([[" in r.message      # small inputs are printed
    assert_caught(chk(lambda V, F: _areas(V, F, rule="barycentric")), partial=False)
    assert_caught(chk(lambda V, F: _areas(V, F, rule="swapped")), partial=True)
    assert_caught(chk(lambda V, F: _areas(V, F, rule="per_corner")), partial=True)
    assert_caught(chk(lambda V, F: _areas(V, F, factor=4.0)), partial=True)               # 1/4 instead of 1/8
    assert_caught(chk(lambda V, F: _areas(V, F, own_cot=True)), partial=True)
    r = chk(lambda V, F: _areas(V, F, rule="voronoi"), hidden=True)
    assert any(not o.passed and o.hidden for o in r.outcomes)


def test_mixed_areas_partition_the_surface_on_every_case():
    for case in ch08.cases("mixed_voronoi_areas", hidden=True):
        V, F = case.args
        A = S8.my_mixed_voronoi_areas(V, F)
        assert np.isclose(A.sum(), ddg.surface_area(V, F)) and np.all(A[np.unique(F)] > 0), case.label


def _hn(V, F, *, sign=1.0, half=True, area="mixed", guard=True, weights="cotan"):
    """The mean-curvature normal with one thing changed."""
    V, F = np.asarray(V, float), np.asarray(F)
    dot, cot, *_ = _corner_data(V, F)
    LX = np.zeros_like(V)
    for c in range(3):
        i, j = F[:, (c + 1) % 3], F[:, (c + 2) % 3]
        w = cot[:, c, None] if weights == "cotan" else 1.0
        np.add.at(LX, i, w * (V[i] - V[j]))
        np.add.at(LX, j, -w * (V[i] - V[j]))
    A = S8.my_mixed_voronoi_areas(V, F) if area == "mixed" else _areas(V, F, rule="barycentric")
    den = (4.0 if half else 2.0) * A[:, None]
    with np.errstate(invalid="ignore", divide="ignore"):
        out = LX / den if not guard else np.divide(LX, den, out=np.zeros_like(LX), where=den > 0)
    return sign * out


def test_mean_curvature_normal_wrong_answers():
    chk = ch08.check_mean_curvature_normal
    assert chk(S8.my_mean_curvature_normal, hidden=True)
    assert chk(lambda V, F: _hn(V, F), hidden=True)
    r = assert_caught(chk(lambda V, F: _hn(V, F, sign=-1.0)), partial=False)             # points inwards
    assert "icosphere(2), radius 2" in r.message
    assert_caught(chk(lambda V, F: _hn(V, F, half=False)), partial=False)                # -M^-1 L x = 2 H n
    assert_caught(chk(lambda V, F: _hn(V, F, area="barycentric")), partial=False)        # the wrong cell
    assert_caught(chk(lambda V, F: _hn(V, F, weights="uniform")), partial=False)         # the umbrella operator
    r = chk(lambda V, F: _hn(V, F, guard=False))                                  # NaN at an unused vertex
    assert r                                                                       # visible cases: no unused vertex
    r = chk(lambda V, F: _hn(V, F, guard=False), hidden=True)
    assert not r and 0 < r.points < 4 and "NaN" in r.message and "unused vertex" in r.message


def test_reference_is_off_limits_and_warm_ups_keep_their_behaviour():
    r = ch08.check_mixed_voronoi_areas(lambda V, F: ddg.vertex_areas(V, F))
    assert r.points == 0 and r.forbidden_calls == ("geomlab.ddg.vertex_areas",)
    from geomlab.laplacian import cotan_laplacian
    r = ch08.check_mean_curvature_normal(lambda V, F: -0.5 * (cotan_laplacian(V, F) @ V)
                                         / (S8.my_mixed_voronoi_areas(V, F)[:, None]))
    assert r.points == 0 and "geomlab.laplacian.cotan_laplacian" in r.forbidden_calls
    for name in ("angle_defect", "vertex_normals", "volume"):
        r = getattr(ch08, f"check_{name}")(getattr(S8, f"my_{name}"), hidden=True)
        assert r and r.n_cases > len(ch08.cases(name)), (name, str(r))
    assert ch08.check_vertex_normals(lambda V, F: ddg.vertex_normals(V, F, weighting="angle"), weighting="angle",
                                     hidden=True)
