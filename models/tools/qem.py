"""Quadric-error-metric mesh simplification by edge collapse (Garland & Heckbert, SIGGRAPH 1997).

Pure Python 3 standard library, deterministic (no randomness, no hash-order dependence).

Outline
-------
* Every vertex starts with the sum of the plane quadrics K_p = w * p p^T of its faces, where
  p = (n, -n.x0) is the face plane and w its area. Boundary edges (used by one face) add a
  heavily weighted quadric of the plane through the edge perpendicular to its face, so an open
  border keeps its shape (the bunny is closed, so this never fires there).
* The cost of collapsing edge (a, b) is v^T (Q_a + Q_b) v at the best of: the optimal position
  (solve the 3x3 system, when it is well conditioned and not far from the edge), the two
  end points and the midpoint.
* Candidates live in a binary heap with lazy invalidation: each vertex carries a stamp that is
  bumped whenever its neighbourhood changes; popped entries with old stamps are ignored.
* A collapse is rejected (the next-cheapest position is tried, then the edge is dropped until
  its neighbourhood changes) if it would
    - break the link condition (the shared neighbours of a and b must be exactly the apexes of
      the faces on the edge), which rules out non-manifold edges, duplicate faces and pinches,
    - join two border vertices through an interior edge,
    - flip or strongly turn any surviving face (normal turns by more than MAX_TURN_DEG),
    - fold a moved face sharply against a neighbour (normals more than MAX_FOLD_DEG apart),
    - create a zero-area face, or a sliver much worse than the face it replaces.
"""

import heapq
import math

MAX_TURN_DEG = 75.0          # largest allowed turn of a surviving face's normal
MIN_QUALITY = 0.12           # faces below this shape quality must not get worse
MAX_FOLD_DEG = 120.0         # largest allowed angle between the normals of two neighbouring faces
BOUNDARY_WEIGHT = 1000.0     # weight of the border-preserving planes (times edge length^2)

_COS_MAX_TURN = math.cos(math.radians(MAX_TURN_DEG))
_COS_MAX_FOLD = math.cos(math.radians(MAX_FOLD_DEG))
_SQRT3x4 = 4.0 * math.sqrt(3.0)


def _sub(a, b):
    return (a[0] - b[0], a[1] - b[1], a[2] - b[2])


def _cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def _plane_quadric(n, d, w):
    """w * (n, d)(n, d)^T as the 10 distinct entries of the symmetric 4x4 matrix."""
    a, b, c = n
    return (w * a * a, w * a * b, w * a * c, w * a * d,
            w * b * b, w * b * c, w * b * d,
            w * c * c, w * c * d,
            w * d * d)


def _qadd(q, r):
    return tuple(x + y for x, y in zip(q, r))


def _qerr(q, p):
    x, y, z = p
    a2, ab, ac, ad, b2, bc, bd, c2, cd, d2 = q
    e = (a2 * x * x + 2.0 * ab * x * y + 2.0 * ac * x * z + 2.0 * ad * x
         + b2 * y * y + 2.0 * bc * y * z + 2.0 * bd * y
         + c2 * z * z + 2.0 * cd * z + d2)
    return e if e > 0.0 else 0.0


def _qoptimum(q):
    """Minimiser of the quadric, or None when the 3x3 system is (nearly) singular."""
    a2, ab, ac, ad, b2, bc, bd, c2, cd, _ = q
    # cofactors of the symmetric matrix [[a2,ab,ac],[ab,b2,bc],[ac,bc,c2]]
    c00 = b2 * c2 - bc * bc
    c01 = ac * bc - ab * c2
    c02 = ab * bc - ac * b2
    det = a2 * c00 + ab * c01 + ac * c02
    tr = a2 + b2 + c2
    if tr <= 0.0 or abs(det) <= 1e-9 * tr * tr * tr:
        return None
    c11 = a2 * c2 - ac * ac
    c12 = ab * ac - a2 * bc
    c22 = a2 * b2 - ab * ab
    rx, ry, rz = -ad, -bd, -cd
    inv = 1.0 / det
    return ((c00 * rx + c01 * ry + c02 * rz) * inv,
            (c01 * rx + c11 * ry + c12 * rz) * inv,
            (c02 * rx + c12 * ry + c22 * rz) * inv)


def _quality(p0, p1, p2):
    """(twice the area, shape quality in [0, 1]: 1 for equilateral, 0 for degenerate)."""
    n = _cross(_sub(p1, p0), _sub(p2, p0))
    a2 = math.sqrt(_dot(n, n))
    e0 = _sub(p1, p0)
    e1 = _sub(p2, p1)
    e2 = _sub(p0, p2)
    s = _dot(e0, e0) + _dot(e1, e1) + _dot(e2, e2)
    if s <= 0.0:
        return n, 0.0, 0.0
    return n, a2, _SQRT3x4 * 0.5 * a2 / s


class Simplifier:
    def __init__(self, positions, faces):
        self.P = [tuple(float(c) for c in p) for p in positions]
        self.F = [list(f) for f in faces]
        nv = len(self.P)
        self.alive = [False] * nv
        self.vf = [set() for _ in range(nv)]
        for fi, f in enumerate(self.F):
            if len(set(f)) != 3:
                raise ValueError("face %d %r is degenerate" % (fi, f))
            for v in f:
                self.vf[v].add(fi)
                self.alive[v] = True
        self.nalive = sum(self.alive)
        self.stamp = [0] * nv
        self.border = [False] * nv
        self.Q = [(0.0,) * 10 for _ in range(nv)]
        # scale for "zero area" tests
        lo = [min(p[k] for p in self.P) for k in range(3)]
        hi = [max(p[k] for p in self.P) for k in range(3)]
        diag2 = sum((hi[k] - lo[k]) ** 2 for k in range(3))
        self.area_eps = 1e-12 * diag2
        self._init_quadrics()
        self.heap = []
        self.collapses = 0
        self.rejected = 0

    # ------------------------------------------------------------------ set-up
    def _init_quadrics(self):
        P, F, Q = self.P, self.F, self.Q
        edge_faces = {}
        for fi, f in enumerate(F):
            p0, p1, p2 = P[f[0]], P[f[1]], P[f[2]]
            n = _cross(_sub(p1, p0), _sub(p2, p0))
            ln = math.sqrt(_dot(n, n))
            if ln == 0.0:
                continue
            u = (n[0] / ln, n[1] / ln, n[2] / ln)
            K = _plane_quadric(u, -_dot(u, p0), 0.5 * ln)
            for v in f:
                Q[v] = _qadd(Q[v], K)
            for k in range(3):
                a, b = f[k], f[(k + 1) % 3]
                key = (a, b) if a < b else (b, a)
                edge_faces.setdefault(key, []).append((fi, a, b))
        for key in sorted(edge_faces):
            lst = edge_faces[key]
            if len(lst) != 1:
                continue
            fi, a, b = lst[0]
            f = F[fi]
            p0, p1, p2 = P[f[0]], P[f[1]], P[f[2]]
            n = _cross(_sub(p1, p0), _sub(p2, p0))
            e = _sub(P[b], P[a])
            m = _cross(e, n)
            lm = math.sqrt(_dot(m, m))
            if lm == 0.0:
                continue
            m = (m[0] / lm, m[1] / lm, m[2] / lm)
            K = _plane_quadric(m, -_dot(m, P[a]), BOUNDARY_WEIGHT * _dot(e, e))
            Q[a] = _qadd(Q[a], K)
            Q[b] = _qadd(Q[b], K)
            self.border[a] = True
            self.border[b] = True

    # ------------------------------------------------------------------ topology helpers
    def neighbours(self, v):
        out = set()
        for fi in self.vf[v]:
            out.update(self.F[fi])
        out.discard(v)
        return out

    def candidates(self, a, b):
        """Positions for collapsing edge (a, b), sorted by (error, kind)."""
        q = _qadd(self.Q[a], self.Q[b])
        pa, pb = self.P[a], self.P[b]
        mid = ((pa[0] + pb[0]) * 0.5, (pa[1] + pb[1]) * 0.5, (pa[2] + pb[2]) * 0.5)
        cands = []
        opt = _qoptimum(q)
        if opt is not None:
            e = _sub(pb, pa)
            r = _sub(opt, mid)
            # keep the optimum only when it lies near the edge (ill-conditioned systems wander)
            if _dot(r, r) <= 4.0 * _dot(e, e):
                cands.append((_qerr(q, opt), 0, opt))
        cands.append((_qerr(q, pa), 1, pa))
        cands.append((_qerr(q, pb), 2, pb))
        cands.append((_qerr(q, mid), 3, mid))
        cands.sort(key=lambda c: (c[0], c[1]))
        return cands

    def topology_ok(self, a, b):
        shared = self.vf[a] & self.vf[b]
        if not shared:
            return None
        apex = set()
        for fi in shared:
            for v in self.F[fi]:
                if v != a and v != b:
                    apex.add(v)
        if self.neighbours(a) & self.neighbours(b) != apex:
            return None
        if len(shared) == 2 and self.border[a] and self.border[b]:
            return None
        if len(shared) > 2:
            return None
        # never shrink a closed component below a tetrahedron
        if len(self.neighbours(a) | self.neighbours(b)) <= 3:
            return None
        return shared

    def geometry_ok(self, a, b, shared, p):
        P, F = self.P, self.F
        changed = {}
        for v in (a, b):
            for fi in self.vf[v]:
                if fi in shared or fi in changed:
                    continue
                f = F[fi]
                old = [P[i] for i in f]
                new = [p if (i == a or i == b) else P[i] for i in f]
                n_old, a_old, q_old = _quality(*old)
                n_new, a_new, q_new = _quality(*new)
                if a_new <= self.area_eps:
                    return False
                if _dot(n_old, n_new) < _COS_MAX_TURN * a_old * a_new:
                    return False
                if q_new < MIN_QUALITY and q_new < q_old:
                    return False
                changed[fi] = (n_new, a_new)
        # no sharp folds between a moved face and its neighbours (as they will be afterwards)
        for fi in sorted(changed):
            n1, l1 = changed[fi]
            f = [a if i == b else i for i in F[fi]]
            for k in range(3):
                x, y = f[k], f[(k + 1) % 3]
                if x == a or y == a:
                    o = y if x == a else x
                    around = (self.vf[a] | self.vf[b]) & self.vf[o]
                else:
                    around = self.vf[x] & self.vf[y]
                for fj in around:
                    if fj == fi or fj in shared:
                        continue
                    if fj in changed:
                        if fj < fi:
                            continue            # pair already checked from the other side
                        n2, l2 = changed[fj]
                    else:
                        g = F[fj]
                        n2, l2, _ = _quality(P[g[0]], P[g[1]], P[g[2]])
                    if _dot(n1, n2) < _COS_MAX_FOLD * l1 * l2:
                        return False
        return True

    # ------------------------------------------------------------------ queue
    def push(self, a, b, start=0):
        if a > b:
            a, b = b, a
        cands = self.candidates(a, b)
        if start >= len(cands):
            return
        heapq.heappush(self.heap, (cands[start][0], a, b, self.stamp[a], self.stamp[b], start))

    def collapse(self, a, b, shared, p):
        P, F, vf = self.P, self.F, self.vf
        P[a] = p
        self.Q[a] = _qadd(self.Q[a], self.Q[b])
        self.border[a] = self.border[a] or self.border[b]
        for fi in shared:
            for v in F[fi]:
                vf[v].discard(fi)
            F[fi] = None
        for fi in sorted(vf[b]):
            f = F[fi]
            F[fi] = [a if i == b else i for i in f]
            vf[a].add(fi)
        vf[b] = set()
        self.alive[b] = False
        self.nalive -= 1
        self.collapses += 1
        ring = sorted(self.neighbours(a))
        self.stamp[a] += 1
        self.stamp[b] += 1
        for w in ring:
            self.stamp[w] += 1
        todo = set()
        for w in [a] + ring:
            for x in self.neighbours(w):
                todo.add((w, x) if w < x else (x, w))
        for e in sorted(todo):
            self.push(*e)

    def run(self, target_vertices):
        edges = set()
        for f in self.F:
            if f is None:
                continue
            for k in range(3):
                x, y = f[k], f[(k + 1) % 3]
                edges.add((x, y) if x < y else (y, x))
        for e in sorted(edges):
            self.push(*e)
        while self.nalive > target_vertices and self.heap:
            cost, a, b, sa, sb, start = heapq.heappop(self.heap)
            if not (self.alive[a] and self.alive[b]):
                continue
            if sa != self.stamp[a] or sb != self.stamp[b]:
                continue
            shared = self.topology_ok(a, b)
            if shared is None:
                self.rejected += 1
                continue
            cands = self.candidates(a, b)
            for j in range(start, len(cands)):
                if self.geometry_ok(a, b, shared, cands[j][2]):
                    break
            else:
                self.rejected += 1
                continue
            if j != start:
                heapq.heappush(self.heap, (cands[j][0], a, b, sa, sb, j))
                continue
            self.collapse(a, b, shared, cands[j][2])
        if self.nalive > target_vertices:
            raise RuntimeError("simplification stalled at %d vertices (target %d)"
                               % (self.nalive, target_vertices))

    def result(self):
        """(positions, faces) with vertices renumbered in their original order."""
        remap = {}
        positions = []
        for v in range(len(self.P)):
            if self.alive[v]:
                remap[v] = len(positions)
                positions.append(self.P[v])
        faces = [[remap[i] for i in f] for f in self.F if f is not None]
        return positions, faces


def simplify(positions, faces, target_vertices):
    """Simplify a triangle mesh to `target_vertices` vertices. Returns (positions, faces, stats)."""
    s = Simplifier(positions, faces)
    s.run(target_vertices)
    pos, fac = s.result()
    return pos, fac, {"collapses": s.collapses, "rejected": s.rejected}
