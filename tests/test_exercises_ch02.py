"""Tests for geomlab.exercises.ch02: references pass, wrong answers fail, stubs are TODO."""
import numpy as np
import pytest

from geomlab import mesh
from geomlab.adjacency import Adjacency
from geomlab.exercises import ch02


def stub(*a):
    raise NotImplementedError


def test_euler():
    assert ch02.check_euler_characteristic(mesh.euler_characteristic)
    r = ch02.check_euler_characteristic(lambda F: int(np.max(F)) + 1 - len(mesh.edges(F)) + len(F))
    assert not r and "unused" in str(r)                   # counting unreferenced vertices is wrong
    assert not ch02.check_euler_characteristic(lambda F: 2)
    r = ch02.check_euler_characteristic(stub)
    assert not r and str(r).startswith("TODO")


def test_boundary_loops():
    assert ch02.check_boundary_loop_count(lambda F: len(mesh.boundary_loops(F)))
    wrong = lambda F: int(len(mesh.boundary_edges(F)) > 0)     # "has a boundary" is not the count
    r = ch02.check_boundary_loop_count(wrong)
    assert not r and "annulus" in str(r)
    assert not ch02.check_boundary_loop_count(lambda F: "one")
    assert str(ch02.check_boundary_loop_count(stub)).startswith("TODO")


def test_one_ring():
    assert ch02.check_one_ring(lambda F, v: Adjacency(F).vv(v)[::-1])      # any order
    r = ch02.check_one_ring(lambda F, v: np.unique(F[np.any(F == v, 1)]))   # includes v itself
    assert not r and "FAIL" in str(r)
    r = ch02.check_one_ring(lambda F, v: np.concatenate([Adjacency(F).vv(v)] * 2))
    assert not r and "twice" in str(r)
    assert str(ch02.check_one_ring(stub)).startswith("TODO")


def test_edges():
    assert ch02.check_edges(mesh.edges)
    assert not ch02.check_edges(lambda F: mesh.edges(F)[::-1])
    assert not ch02.check_edges(lambda F: np.sort(F[:, :2], 1))
    assert not ch02.check_edges(lambda F: 1 / 0)            # an exception is a FAIL, not a crash


# ----------------------------------------------------------------------------- core exercises


from geomlab.halfedge import HalfEdgeMesh

from exercise_support import assert_caught, solution_module

sol = solution_module(2)


def wrong(r, name):
    """Implemented, failed, and the message names the case and how to get its inputs."""
    return assert_caught(r, lookup=f'ch02.cases("{name}")')


def test_halfedge_arrays_any_numbering_passes():
    assert ch02.check_halfedge_arrays(sol.my_halfedge_arrays, hidden=True)
    rng = np.random.default_rng(0)

    def renumbered(F):                               # a random relabelling of the half-edges is just as right
        nxt, twin, to, face = sol.my_halfedge_arrays(F)
        p = rng.permutation(len(to))                 # new id of old half-edge h is p[h]
        inv = np.argsort(p)
        return p[nxt[inv]], p[twin[inv]], to[inv], face[inv]

    assert ch02.check_halfedge_arrays(renumbered, hidden=True)


def test_halfedge_arrays_wrong_answers():
    def no_boundary_halfedges(F):                    # only the 3m face sides; twin -1 across the boundary
        nxt, twin, to, face = sol.my_halfedge_arrays(F)
        k = 3 * len(F)
        tw = np.where(twin[:k] < k, twin[:k], -1)
        return nxt[:k], tw, to[:k], face[:k]

    def boundary_next_backwards(F):                  # boundary next = the boundary half-edge arriving at the source
        nxt, twin, to, face = (x.copy() for x in sol.my_halfedge_arrays(F))
        b = np.flatnonzero(face < 0)
        prev = np.empty_like(nxt)
        prev[nxt] = np.arange(len(nxt))
        nxt[b] = prev[b]
        return nxt, twin, to, face

    def next_clockwise(F):                           # next = the previous side of the face
        nxt, twin, to, face = (x.copy() for x in sol.my_halfedge_arrays(F))
        k = 3 * len(F)
        h = np.arange(k)
        nxt[:k] = 3 * (h // 3) + (h + 2) % 3
        return nxt, twin, to, face

    def vertex_is_the_source(F):                     # stores where the half-edge starts, not where it points
        nxt, twin, to, face = sol.my_halfedge_arrays(F)
        return nxt, twin, to[twin], face

    def boundary_gets_the_twins_face(F):             # boundary half-edges take the face across instead of -1
        nxt, twin, to, face = (x.copy() for x in sol.my_halfedge_arrays(F))
        b = face < 0
        face[b] = face[twin[b]]
        return nxt, twin, to, face

    r = wrong(ch02.check_halfedge_arrays(no_boundary_halfedges), "halfedge_arrays")
    assert 0 < r.points < 5 and "boundary half-edges" in r.message          # closed meshes still pass
    r = wrong(ch02.check_halfedge_arrays(boundary_next_backwards), "halfedge_arrays")
    assert 0 < r.points < 5 and "boundary half-edge leaving" in r.message
    r = wrong(ch02.check_halfedge_arrays(next_clockwise), "halfedge_arrays")
    assert r.points == 0 and "following side of face" in r.message
    r = wrong(ch02.check_halfedge_arrays(vertex_is_the_source), "halfedge_arrays")
    assert r.points == 0 and "face" in r.message
    r = wrong(ch02.check_halfedge_arrays(boundary_gets_the_twins_face), "halfedge_arrays")
    assert 0 < r.points < 5 and "expected face -1" in r.message
    r = ch02.check_halfedge_arrays(lambda F: sol.my_halfedge_arrays(F)[:3])
    assert not r and "expected 4" in r.message


def test_edge_flip_result_is_a_valid_mesh_with_the_other_diagonal():
    for c in ch02.cases("edge_flip", hidden=True):
        nxt, twin, to, face, h = c.args
        out = sol.my_edge_flip(nxt, twin, to, face, h)
        hm = HalfEdgeMesh(np.zeros((int(to.max()) + 1, 3)), out[2], out[3], out[0], np.argsort(out[0]), out[1],
                          np.full(int(to.max()) + 1, -1), np.zeros(0, dtype=np.int64))
        H = np.arange(len(to))
        assert np.all(out[1][out[1]] == H) and np.all(out[0][np.argsort(out[0])] == H)
        inner = out[3] >= 0
        assert np.all((out[0][out[0][out[0]]] == H)[inner])
        assert np.all(out[2][out[1]][out[0]] == out[2])                      # source(next(h)) = vertex(h)
        a, b = to[nxt[h]], to[nxt[twin[h]]]
        assert {int(out[2][h]), int(out[2][out[1][h]])} == {int(a), int(b)}
        assert hm.n_halfedges == len(to)


def test_edge_flip_wrong_answers():
    def faces_not_updated(next, twin, vertex, face, h):
        nxt, tw, to, fc = sol.my_edge_flip(next, twin, vertex, face, h)
        return nxt, tw, to, face.copy()

    def vertex_not_updated(next, twin, vertex, face, h):
        nxt, tw, to, fc = sol.my_edge_flip(next, twin, vertex, face, h)
        return nxt, tw, vertex.copy(), fc

    def roles_of_h_and_twin_exchanged(next, twin, vertex, face, h):   # a valid flip, but h ends up in f1
        nxt, tw, to, fc = (np.array(x) for x in (next, twin, vertex, face))
        t = tw[h]
        h1, t1 = nxt[h], nxt[t]
        h2, t2 = nxt[h1], nxt[t1]
        a, b = to[h1], to[t1]
        f0, f1 = fc[h], fc[t]
        to[t], to[h] = a, b
        nxt[t1], nxt[t], nxt[h2] = t, h2, t1
        nxt[h1], nxt[h], nxt[t2] = h, t2, h1
        fc[t1], fc[t], fc[h1], fc[h] = f0, f0, f1, f1
        return nxt, tw, to, fc

    def rebuilt_from_faces(next, twin, vertex, face, h):             # right faces, but every number changes
        F = np.zeros((face.max() + 1, 3), dtype=int)
        nxt, tw, to, fc = sol.my_edge_flip(next, twin, vertex, face, h)
        for f in range(len(F)):
            g = int(np.flatnonzero(fc == f)[0])
            F[f] = [to[nxt[nxt[g]]], to[g], to[nxt[g]]]
        return sol.my_halfedge_arrays(F)

    r = wrong(ch02.check_edge_flip(faces_not_updated), "edge_flip")
    assert r.points == 0 and r.message.split(": the result ")[1].startswith("face")
    r = wrong(ch02.check_edge_flip(vertex_not_updated), "edge_flip")
    assert r.points == 0 and "vertex" in r.message
    r = wrong(ch02.check_edge_flip(roles_of_h_and_twin_exchanged), "edge_flip")
    assert r.points == 0
    r = wrong(ch02.check_edge_flip(rebuilt_from_faces), "edge_flip")
    assert r.points < 3 and "keeps every half-edge's number" in r.message


def test_core_stubs_are_todo():
    for check in (ch02.check_halfedge_arrays, ch02.check_edge_flip):
        r = check(stub)
        assert not r.implemented and r.points == 0 and str(r).startswith("TODO")
