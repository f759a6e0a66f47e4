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
