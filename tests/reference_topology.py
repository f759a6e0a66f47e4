"""An independent, deliberately naive topology reference for the tests (not geomlab.mesh)."""
import numpy as np


def topology(V, F):
    """chi, max faces per edge, boundary loops, consistent orientation, orientable, vertex-manifold."""
    F = np.asarray(F)
    E = np.concatenate([F[:, [0, 1]], F[:, [1, 2]], F[:, [2, 0]]])
    Es = np.sort(E, axis=1)
    uniq, inv, cnt = np.unique(Es, axis=0, return_inverse=True, return_counts=True)
    inv = inv.ravel()
    chi = len(V) - len(uniq) + len(F)
    consistent = len(np.unique(E, axis=0)) == len(E)
    # boundary loops: connected components of the boundary-edge graph
    bnd = uniq[cnt == 1]
    parent = {}

    def find(a):
        while parent.setdefault(a, a) != a:
            parent[a] = parent[parent[a]]
            a = parent[a]
        return a
    for a, b in bnd.tolist():
        parent[find(a)] = find(b)
    loops = len({find(a) for a in np.unique(bnd).tolist()})
    # orientability: a "flip" double cover of the faces (node f = f kept, f + m = f flipped);
    # neighbours traversing their shared edge in the same direction need opposite flips.
    # Orientable iff no face is connected to its own flipped copy.
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    m = len(F)
    face_of = np.tile(np.arange(m), 3)
    order = np.argsort(inv, kind="stable")
    i, j = order[:-1], order[1:]
    pair = (inv[i] == inv[j]) & (cnt[inv[i]] == 2)
    fi, fj = face_of[i[pair]], face_of[j[pair]]
    same = E[i[pair], 0] == E[j[pair], 0]
    a = np.concatenate([fi, fi + m])
    b = np.concatenate([np.where(same, fj + m, fj), np.where(same, fj, fj + m)])
    _, lab2 = connected_components(coo_matrix((np.ones(len(a)), (a, b)), shape=(2 * m, 2 * m)), directed=False)
    orientable = bool(np.all(lab2[:m] != lab2[m:]))
    # vertex manifoldness: corners (face, vertex) around a vertex are joined across shared edges;
    # the vertex is manifold iff its corners form one component (one fan)
    blk = np.repeat(np.arange(3), m)
    start_c = face_of * 3 + blk
    end_c = face_of * 3 + (blk + 1) % 3
    srt = order
    i, j = srt[:-1], srt[1:]
    same_edge = inv[i] == inv[j]
    i, j = i[same_edge], j[same_edge]
    aligned = E[i, 0] == E[j, 0]
    a = np.concatenate([start_c[i], end_c[i]])
    b = np.concatenate([np.where(aligned, start_c[j], end_c[j]), np.where(aligned, end_c[j], start_c[j])])
    G = coo_matrix((np.ones(len(a)), (a, b)), shape=(3 * m, 3 * m))
    _, lab = connected_components(G, directed=False)
    corner_vertex = F.ravel()
    pairs = np.unique(np.stack([corner_vertex, lab], 1), axis=0)
    ncomp = np.bincount(pairs[:, 0], minlength=len(V))
    bad_vertices = np.flatnonzero(ncomp > 1).tolist()
    return dict(chi=int(chi), max_faces_per_edge=int(cnt.max()), boundary_loops=loops,
                consistent=consistent, orientable=orientable, bad_vertices=bad_vertices,
                nonmanifold_edges=[tuple(e) for e in uniq[cnt > 2].tolist()])
