// Building the BVH: a top-down binned SAH build.
//
// Each node's triangles are sorted by their box centres into kBins bins along each
// axis; the planes between bins are the candidate splits, and the surface area
// heuristic picks the plane (or a leaf) with the lowest expected cost:
//     split: kTraversalCost + kTriangleCost * (area(L) * count(L) + area(R) * count(R)) / area(node)
//     leaf:  kTriangleCost * count
// The probability that a ray through a box also passes through a sub-box is about the
// ratio of their surface areas, hence the weights.
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "accel/Bvh.h"

namespace {

constexpr int kBins = 16;
constexpr unsigned kMaxLeafSize = 4;  // a node with more triangles is always split
constexpr float kTraversalCost = 1.0f; // cost of visiting a node, in units of ...
constexpr float kTriangleCost = 1.0f;  // ... one ray-triangle test

constexpr float kInf = std::numeric_limits<float>::infinity();

// Below this depth nodes are split in the middle instead, which halves them: so no
// tree is deeper than kMaxSahDepth + 32, and a traversal stack of BvhMesh::kMaxDepth holds.
constexpr unsigned kMaxSahDepth = 64;
static_assert(kMaxSahDepth + 32 <= BvhMesh::kMaxDepth, "the traversal stack must hold");

// The nearest float at or below x / at or above x.
float floatDown(double x)
{
    const float f = static_cast<float>(x);
    return static_cast<double>(f) > x ? std::nextafter(f, -kInf) : f;
}
float floatUp(double x)
{
    const float f = static_cast<float>(x);
    return static_cast<double>(f) < x ? std::nextafter(f, kInf) : f;
}

struct Box
{
    float m_Lo[3] = {kInf, kInf, kInf};
    float m_Hi[3] = {-kInf, -kInf, -kInf};

    void grow(const Box &b)
    {
        for (int a = 0; a < 3; a++) {
            m_Lo[a] = std::min(m_Lo[a], b.m_Lo[a]);
            m_Hi[a] = std::max(m_Hi[a], b.m_Hi[a]);
        }
    }
    void grow(const float p[3])
    {
        for (int a = 0; a < 3; a++) {
            m_Lo[a] = std::min(m_Lo[a], p[a]);
            m_Hi[a] = std::max(m_Hi[a], p[a]);
        }
    }
    // Half the surface area (the factor 2 cancels in every cost ratio).
    float halfArea() const
    {
        const float dx = m_Hi[0] - m_Lo[0], dy = m_Hi[1] - m_Lo[1], dz = m_Hi[2] - m_Lo[2];
        return dx * dy + dy * dz + dz * dx;
    }
};

// One triangle during the build: its box and its index in the mesh.
struct BuildTriangle
{
    Box m_Box;
    std::uint32_t m_Index;

    // Twice the centre of the box (the factor is the same for all, so it is left out).
    float centre(int axis) const { return m_Box.m_Lo[axis] + m_Box.m_Hi[axis]; }
    void centre(float c[3]) const
    {
        for (int a = 0; a < 3; a++)
            c[a] = centre(a);
    }
};

// A node still to be built: its triangles [m_Begin, m_End) and the box of their centres.
struct Task
{
    std::uint32_t m_Node;
    std::uint32_t m_Begin, m_End;
    Box m_Centres;
    unsigned m_Depth;
};

struct Split
{
    int m_Axis = -1; // -1: none found
    int m_Bin = 0;   // triangles in bins < m_Bin go left
    float m_Cost = kInf;
    Box m_Left, m_Right;
};

} // namespace

// Fills a BvhMesh's nodes, test triangles and index map from its m_Triangles.
class BvhBuilder
{
public:
    explicit BvhBuilder(BvhMesh &mesh) : m_Mesh(mesh) {}

    void build()
    {
        collectTriangles();
        if (m_Build.empty())
            return;
        m_Mesh.m_Nodes.clear();
        m_Mesh.m_Nodes.reserve(2 * m_Build.size() + 1);
        m_Mesh.m_Nodes.resize(2); // the root and the unused slot after it

        Task root{0, 0, static_cast<std::uint32_t>(m_Build.size()), Box{}, 0};
        Box rootBox;
        float c[3];
        for (const BuildTriangle &t : m_Build) {
            rootBox.grow(t.m_Box);
            t.centre(c);
            root.m_Centres.grow(c);
        }
        setBox(0, rootBox);

        std::vector<Task> tasks{root};
        while (!tasks.empty()) {
            const Task task = tasks.back();
            tasks.pop_back();
            subdivide(task, tasks);
        }
        writeLeafOrder();
    }

private:
    // One BuildTriangle per triangle whose vertices are all finite (the others can
    // never be hit: intersectTriangle's determinant is not finite for them). Boxes
    // are widened by a margin far above the rounding error of the triangle test.
    void collectTriangles()
    {
        const std::vector<Triangle> &tris = m_Mesh.m_Triangles;
        if (tris.size() > std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("BvhMesh: too many triangles");
        Real largest = 0;
        for (const Triangle &t : tris)
            for (const vec3 &v : t.m_Vertices)
                if (std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z))
                    largest = std::max({largest, std::fabs(v.x), std::fabs(v.y), std::fabs(v.z)});
        // About 8 float steps at the mesh's largest coordinate.
        const Real margin = std::ldexp(largest, -20);

        m_Build.reserve(tris.size());
        for (std::size_t i = 0; i < tris.size(); i++) {
            const vec3 *v = tris[i].m_Vertices;
            const vec3 lo = glm::min(v[0], glm::min(v[1], v[2]));
            const vec3 hi = glm::max(v[0], glm::max(v[1], v[2]));
            if (!(std::isfinite(lo.x + lo.y + lo.z) && std::isfinite(hi.x + hi.y + hi.z)))
                continue;
            BuildTriangle b;
            for (int a = 0; a < 3; a++) {
                b.m_Box.m_Lo[a] = floatDown(lo[a] - margin);
                b.m_Box.m_Hi[a] = floatUp(hi[a] + margin);
            }
            b.m_Index = static_cast<std::uint32_t>(i);
            m_Build.push_back(b);
        }
    }

    void setBox(std::uint32_t node, const Box &box)
    {
        BvhNode &n = m_Mesh.m_Nodes[node];
        for (int a = 0; a < 3; a++) {
            n.m_Bounds[a] = box.m_Lo[a];
            n.m_Bounds[3 + a] = box.m_Hi[a];
        }
    }

    void makeLeaf(const Task &task)
    {
        BvhNode &n = m_Mesh.m_Nodes[task.m_Node];
        n.m_First = task.m_Begin;
        n.m_Count = task.m_End - task.m_Begin;
    }

    void subdivide(const Task &task, std::vector<Task> &tasks)
    {
        const std::uint32_t count = task.m_End - task.m_Begin;
        if (count <= 1) {
            makeLeaf(task);
            return;
        }
        const Split split = task.m_Depth < kMaxSahDepth ? bestSplit(task) : Split{};
        const float leafCost = kTriangleCost * static_cast<float>(count);
        if (count <= kMaxLeafSize && (split.m_Axis < 0 || leafCost <= split.m_Cost)) {
            makeLeaf(task);
            return;
        }

        Task left{0, task.m_Begin, 0, Box{}, task.m_Depth + 1};
        Task right{0, 0, task.m_End, Box{}, task.m_Depth + 1};
        Box leftBox = split.m_Left, rightBox = split.m_Right;
        if (split.m_Axis >= 0) {
            left.m_End = right.m_Begin = partition(task, split, left.m_Centres, right.m_Centres);
        } else {
            // No plane separates the centres (they coincide), or the tree is already
            // deep: halve the list, split at the median centre of the longest axis.
            left.m_End = right.m_Begin = task.m_Begin + count / 2;
            splitAtMedian(task, left.m_End);
            leftBox = boundsOf(left, left.m_Centres);
            rightBox = boundsOf(right, right.m_Centres);
        }

        // Children are allocated in pairs, so siblings are neighbours in memory.
        std::vector<BvhNode, CacheAlignedAllocator<BvhNode>> &nodes = m_Mesh.m_Nodes;
        const auto first = static_cast<std::uint32_t>(nodes.size());
        nodes.resize(nodes.size() + 2);
        nodes[task.m_Node].m_First = first;
        nodes[task.m_Node].m_Count = 0;
        left.m_Node = first;
        right.m_Node = first + 1;
        setBox(left.m_Node, leftBox);
        setBox(right.m_Node, rightBox);
        tasks.push_back(right);
        tasks.push_back(left);
    }

    // Bins the task's triangles along all three axes and returns the cheapest plane.
    Split bestSplit(const Task &task) const
    {
        Box binBox[3][kBins];
        std::uint32_t binCount[3][kBins] = {};
        float scale[3];
        for (int a = 0; a < 3; a++) {
            const float extent = task.m_Centres.m_Hi[a] - task.m_Centres.m_Lo[a];
            scale[a] = extent > 0 ? kBins * 0.99999f / extent : 0.0f;
        }
        for (std::uint32_t i = task.m_Begin; i < task.m_End; i++) {
            const BuildTriangle &t = m_Build[i];
            for (int a = 0; a < 3; a++) {
                const int b = binOf(t, a, task.m_Centres, scale);
                binBox[a][b].grow(t.m_Box);
                binCount[a][b]++;
            }
        }

        Box nodeBox;
        for (int b = 0; b < kBins; b++)
            nodeBox.grow(binBox[0][b]);
        const float invArea = 1.0f / std::max(nodeBox.halfArea(), std::numeric_limits<float>::min());

        Split best;
        for (int a = 0; a < 3; a++) {
            if (scale[a] == 0)
                continue;
            // Sweep from the right: areas and counts of bins [b, kBins).
            float rightArea[kBins];
            std::uint32_t rightCount[kBins];
            Box acc;
            std::uint32_t n = 0;
            for (int b = kBins - 1; b > 0; b--) {
                acc.grow(binBox[a][b]);
                n += binCount[a][b];
                rightArea[b] = n ? acc.halfArea() : 0.0f;
                rightCount[b] = n;
            }
            // Sweep from the left and evaluate each plane b (between bins b-1 and b).
            Box leftAcc;
            std::uint32_t leftN = 0;
            for (int b = 1; b < kBins; b++) {
                leftAcc.grow(binBox[a][b - 1]);
                leftN += binCount[a][b - 1];
                if (leftN == 0 || rightCount[b] == 0)
                    continue;
                const float cost = kTraversalCost + kTriangleCost * invArea *
                                   (leftAcc.halfArea() * static_cast<float>(leftN) +
                                    rightArea[b] * static_cast<float>(rightCount[b]));
                if (cost < best.m_Cost) {
                    best.m_Cost = cost;
                    best.m_Axis = a;
                    best.m_Bin = b;
                    best.m_Left = leftAcc;
                }
            }
        }
        if (best.m_Axis >= 0) {
            for (int b = best.m_Bin; b < kBins; b++)
                best.m_Right.grow(binBox[best.m_Axis][b]);
        }
        return best;
    }

    static int binOf(const BuildTriangle &t, int axis, const Box &centres, const float scale[3])
    {
        const int b = static_cast<int>((t.centre(axis) - centres.m_Lo[axis]) * scale[axis]);
        return std::min(std::max(b, 0), kBins - 1);
    }

    // Moves the triangles that go left to the front; returns where the right ones begin.
    // Grows the two centre boxes on the way.
    std::uint32_t partition(const Task &task, const Split &split, Box &leftCentres, Box &rightCentres)
    {
        float scale[3] = {0, 0, 0};
        const int a = split.m_Axis;
        scale[a] = kBins * 0.99999f / (task.m_Centres.m_Hi[a] - task.m_Centres.m_Lo[a]);
        std::uint32_t i = task.m_Begin, j = task.m_End;
        float c[3];
        while (i < j) {
            m_Build[i].centre(c);
            if (binOf(m_Build[i], a, task.m_Centres, scale) < split.m_Bin) {
                leftCentres.grow(c);
                i++;
            } else {
                rightCentres.grow(c);
                std::swap(m_Build[i], m_Build[--j]);
            }
        }
        return i;
    }

    void splitAtMedian(const Task &task, std::uint32_t middle)
    {
        int axis = 0;
        for (int a = 1; a < 3; a++)
            if (task.m_Centres.m_Hi[a] - task.m_Centres.m_Lo[a] >
                task.m_Centres.m_Hi[axis] - task.m_Centres.m_Lo[axis])
                axis = a;
        std::nth_element(m_Build.begin() + task.m_Begin, m_Build.begin() + middle,
                         m_Build.begin() + task.m_End,
                         [axis](const BuildTriangle &x, const BuildTriangle &y) {
                             return x.centre(axis) < y.centre(axis);
                         });
    }

    Box boundsOf(const Task &range, Box &centres) const
    {
        Box box;
        float c[3];
        for (std::uint32_t i = range.m_Begin; i < range.m_End; i++) {
            box.grow(m_Build[i].m_Box);
            m_Build[i].centre(c);
            centres.grow(c);
        }
        return box;
    }

    // The leaves refer to m_Build's final order: store the test data in that order.
    void writeLeafOrder()
    {
        m_Mesh.m_TestTriangles.resize(m_Build.size());
        m_Mesh.m_TriangleIndex.resize(m_Build.size());
        for (std::size_t k = 0; k < m_Build.size(); k++) {
            const Triangle &t = m_Mesh.m_Triangles[m_Build[k].m_Index];
            m_Mesh.m_TestTriangles[k] = {t.m_Vertices[0], t.m_Vertices[1] - t.m_Vertices[0],
                                         t.m_Vertices[2] - t.m_Vertices[0]};
            m_Mesh.m_TriangleIndex[k] = m_Build[k].m_Index;
        }
    }

    BvhMesh &m_Mesh;
    std::vector<BuildTriangle> m_Build;
};

BvhMesh::BvhMesh(std::vector<Triangle> triangles) : m_Triangles(std::move(triangles))
{
    BvhBuilder(*this).build();
}

std::size_t BvhMesh::memoryBytes() const
{
    return m_Nodes.size() * sizeof(BvhNode) + m_TestTriangles.size() * sizeof(TestTriangle) +
           m_TriangleIndex.size() * sizeof(std::uint32_t);
}
