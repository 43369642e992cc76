// Building the BVH: a top-down binned SAH build.
//
// Each node's triangles are sorted by their box centres into kBins bins (fewer for
// small nodes) along each axis; the planes between bins are the candidate splits, and the surface area
// heuristic picks the plane (or a leaf) with the lowest expected cost:
//     split: kTraversalCost + kBlockCost * (area(L) * blocks(L) + area(R) * blocks(R)) / area(node)
//     leaf:  kBlockCost * blocks
// where blocks(n) = ceil(n / 4): the traversal tests a leaf's four triangles in one
// pass, so four cost what one does. The probability that a ray through a box also
// passes through a sub-box is about the ratio of their surface areas, hence the weights.
//
// The binary tree is then collapsed into the wide one the traversal walks: a node
// takes its two children, and while it has fewer than BvhNode::kWidth, the child
// with the largest box is replaced by that child's own two children. A node's
// children are stored largest box first (the order in which shadow rays visit them:
// the larger a box, the likelier it blocks the ray).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "accel/Bits.h"
#include "accel/Bvh.h"
#include "accel/Float4.h"
#include "accel/FloatRounding.h"
#include "accel/TriangleBounds.h"

namespace {

constexpr int kBins = 32;
constexpr unsigned kMaxLeafSize = BvhMesh::kMaxLeafSize; // a node with more is always split
constexpr float kTraversalCost = 1.0f;                   // cost of visiting a node, in units of ...
constexpr float kBlockCost = 1.0f;                       // ... testing one block of four triangles

constexpr unsigned kLanes = BvhLeafBlock::kLanes;
// Leaf positions (kLanes per leaf) stay below 2^31 (BvhNode::kLeaf marks a leaf), and
// the last leaf's word below BvhNode::kEmpty.
constexpr std::size_t kMaxLeaves = (std::size_t(1) << 31) / kLanes - 1;

// Blocks of four needed for n triangles.
float blocksFor(std::uint32_t n) { return static_cast<float>((n + kLanes - 1) / kLanes); }

constexpr float kInf = std::numeric_limits<float>::infinity();

// Deeper than this, nodes are split at their median instead, which halves them: so
// no tree is deeper than kMaxSahDepth + 32, and a traversal stack of
// BvhMesh::kMaxDepth entries always suffices.
constexpr unsigned kMaxSahDepth = 64;
static_assert(kMaxSahDepth + 32 <= BvhMesh::kMaxDepth, "the traversal stack must hold");

// An axis-aligned box; lane 3 of both corners is unused (kept finite).
struct Box
{
    Float4 m_Lo{kInf, kInf, kInf, 0};
    Float4 m_Hi{-kInf, -kInf, -kInf, 0};

    void grow(const Box &b)
    {
        m_Lo = min(m_Lo, b.m_Lo);
        m_Hi = max(m_Hi, b.m_Hi);
    }
    // Half the surface area (the factor 2 cancels in every cost ratio).
    float halfArea() const
    {
        const Float4 d = m_Hi - m_Lo;
        return d[0] * d[1] + d[1] * d[2] + d[2] * d[0];
    }
};

// A node of the binary tree built first: m_Bounds[0..2] its low corner, [3..5] its
// high corner; children m_First and m_First + 1 (m_Count == 0) or a leaf of
// triangles m_First .. m_First + m_Count - 1.
struct BinaryNode
{
    float m_Bounds[6];
    std::uint32_t m_First;
    std::uint32_t m_Count;

    bool isLeaf() const { return m_Count > 0; }
    float halfArea() const
    {
        const float dx = m_Bounds[3] - m_Bounds[0], dy = m_Bounds[4] - m_Bounds[1], dz = m_Bounds[5] - m_Bounds[2];
        return dx * dy + dy * dz + dz * dx;
    }
};

// Twice the centre of a triangle's box (the factor is the same for all, so it is
// left out), as a box of one point so that centres can be bounded with grow().
Box centreOf(const Box &b)
{
    Box c;
    c.m_Lo = c.m_Hi = b.m_Lo + b.m_Hi;
    return c;
}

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

// Which of m_Count bins (at most kBins) a triangle's centre falls into along each
// axis, the bins dividing the task's centre box evenly.
struct Binning
{
    int m_Count;
    Float4 m_Origin;
    Float4 m_Scale; // 0 along an axis where all centres coincide
    Float4 m_Last;  // m_Count - 1

    Binning(const Box &centres, std::uint32_t triangles)
        // Small nodes get fewer bins: as good a split, for less work.
        : m_Count(static_cast<int>(std::min<std::uint32_t>(kBins, 4 + triangles / 2))), m_Origin(centres.m_Lo),
          m_Last(float(m_Count - 1))
    {
        const Float4 extent = centres.m_Hi - centres.m_Lo;
        float scale[3];
        for (int a = 0; a < 3; a++)
            scale[a] = extent[a] > 0 ? float(m_Count) * 0.99999f / extent[a] : 0.0f;
        m_Scale = Float4(scale[0], scale[1], scale[2], 0);
    }

    bool usable(int axis) const { return m_Scale[axis] > 0; }

    void bins(const Box &triangle, int out[4]) const
    {
        const Float4 x = (triangle.m_Lo + triangle.m_Hi - m_Origin) * m_Scale;
        min(max(x, Float4(0.0f)), m_Last).toInt(out);
    }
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
        if (!m_Boxes.empty()) {
            buildTree();
            m_Mesh.m_Nodes.clear();
            m_Mesh.m_Nodes.reserve(m_Nodes.size() / 2 + 1);
            collapse(0);
            const BvhNode &root = m_Mesh.m_Nodes[0];
            for (int c = 0; c < BvhNode::kWidth && !root.isEmpty(c); c++)
                for (int a = 0; a < 3; a++)
                    m_Mesh.m_BoxReach = std::max(
                        {m_Mesh.m_BoxReach, std::fabs(Real(root.m_Lo[a][c])), std::fabs(Real(root.m_Hi[a][c]))});
        }
        writeBlocks();
    }

private:
    void buildTree()
    {
        m_Nodes.clear();
        m_Nodes.reserve(2 * m_Boxes.size());
        m_Nodes.resize(1); // the root

        Task root{0, 0, static_cast<std::uint32_t>(m_Boxes.size()), Box{}, 0};
        setBox(0, boundsOf(root, root.m_Centres));
        std::vector<Task> tasks{root};
        while (!tasks.empty()) {
            const Task task = tasks.back();
            tasks.pop_back();
            subdivide(task, tasks);
        }
    }

    // Sorts the triangles (TriangleBounds.h): those that can never be hit are left
    // out, thin ones go to m_Thin, the others get their widened box in floats
    // rounded outwards.
    void collectTriangles()
    {
        const std::vector<Triangle> &tris = m_Mesh.m_Triangles;
        // Triangle and vertex numbers must fit 32 bits.
        if (tris.size() > std::numeric_limits<std::uint32_t>::max() / 3)
            throw std::length_error("BvhMesh: too many triangles");
        const Real margin = boundsMargin(tris);
        m_Boxes.reserve(tris.size());
        m_Index.reserve(tris.size());
        for (std::size_t i = 0; i < tris.size(); i++) {
            const TriangleBounds t = triangleBounds(tris[i], margin);
            if (t.m_Kind == TriangleKind::Thin)
                m_Thin.push_back(static_cast<std::uint32_t>(i));
            if (t.m_Kind != TriangleKind::Boxed)
                continue;
            Box b;
            b.m_Lo = Float4(floatAtOrBelow(t.m_Lo.x), floatAtOrBelow(t.m_Lo.y), floatAtOrBelow(t.m_Lo.z), 0);
            b.m_Hi = Float4(floatAtOrAbove(t.m_Hi.x), floatAtOrAbove(t.m_Hi.y), floatAtOrAbove(t.m_Hi.z), 0);
            m_Boxes.push_back(b);
            m_Index.push_back(static_cast<std::uint32_t>(i));
        }
    }

    // Writes the wide node for binary node b (see the top of this file) and the
    // nodes below it; returns its index in m_Mesh.m_Nodes.
    std::uint32_t collapse(std::uint32_t b)
    {
        std::uint32_t kids[BvhNode::kWidth];
        int n = 0;
        if (m_Nodes[b].isLeaf()) {
            kids[n++] = b; // only the root can be a leaf: a tree of one leaf
        } else {
            kids[n++] = m_Nodes[b].m_First;
            kids[n++] = m_Nodes[b].m_First + 1;
        }
        // Which child to open next: the largest box, but a child with two leaves
        // counts four times its area, since left closed it would become a node of
        // its own with only two slots used.
        auto priority = [this](std::uint32_t kid) {
            const BinaryNode &k = m_Nodes[kid];
            const bool twoLeaves = m_Nodes[k.m_First].isLeaf() && m_Nodes[k.m_First + 1].isLeaf();
            return k.halfArea() * (twoLeaves ? 4.0f : 1.0f);
        };
        while (n < BvhNode::kWidth) {
            int widest = -1;
            for (int i = 0; i < n; i++)
                if (!m_Nodes[kids[i]].isLeaf() && (widest < 0 || priority(kids[i]) > priority(kids[widest])))
                    widest = i;
            if (widest < 0)
                break;
            const std::uint32_t first = m_Nodes[kids[widest]].m_First;
            kids[widest] = first;
            kids[n++] = first + 1;
        }

        // Largest box first (see the top of this file).
        std::sort(kids, kids + n,
                  [this](std::uint32_t x, std::uint32_t y) { return m_Nodes[x].halfArea() > m_Nodes[y].halfArea(); });

        const auto index = static_cast<std::uint32_t>(m_Mesh.m_Nodes.size());
        BvhNode node;
        for (int c = 0; c < BvhNode::kWidth; c++) {
            for (int a = 0; a < 3; a++) {
                node.m_Lo[a][c] = c < n ? m_Nodes[kids[c]].m_Bounds[a] : kInf;
                node.m_Hi[a][c] = c < n ? m_Nodes[kids[c]].m_Bounds[3 + a] : -kInf;
            }
            node.m_Child[c] = c < n ? 0 : BvhNode::kEmpty; // a node's index: filled in below
            if (c < n && m_Nodes[kids[c]].isLeaf()) {
                // A leaf: a block of its own, at the next position of the leaf order.
                if (m_Leaves.size() >= kMaxLeaves)
                    throw std::length_error("BvhMesh: too many leaves");
                node.m_Child[c] = BvhNode::kLeaf | static_cast<std::uint32_t>(m_Leaves.size() * kLanes) |
                                  (m_Nodes[kids[c]].m_Count - 1);
                m_Leaves.push_back(kids[c]);
            }
        }
        m_Mesh.m_Nodes.push_back(node);
        for (int c = 0; c < n; c++)
            if (!m_Nodes[kids[c]].isLeaf()) {
                const std::uint32_t child = collapse(kids[c]);
                m_Mesh.m_Nodes[index].m_Child[c] = child;
            }
        return index;
    }

    void setBox(std::uint32_t node, const Box &box)
    {
        BinaryNode &n = m_Nodes[node];
        for (int a = 0; a < 3; a++) {
            n.m_Bounds[a] = box.m_Lo[a];
            n.m_Bounds[3 + a] = box.m_Hi[a];
        }
    }

    void makeLeaf(const Task &task)
    {
        BinaryNode &n = m_Nodes[task.m_Node];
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
        const float leafCost = kBlockCost * blocksFor(count);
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
        const auto first = static_cast<std::uint32_t>(m_Nodes.size());
        m_Nodes.resize(m_Nodes.size() + 2);
        m_Nodes[task.m_Node].m_First = first;
        m_Nodes[task.m_Node].m_Count = 0;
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
        const Binning binning(task.m_Centres, task.m_End - task.m_Begin);
        const int nBins = binning.m_Count;
        for (std::uint32_t i = task.m_Begin; i < task.m_End; i++) {
            const Box &t = m_Boxes[i];
            int bin[4];
            binning.bins(t, bin);
            for (int a = 0; a < 3; a++) {
                binBox[a][bin[a]].grow(t);
                binCount[a][bin[a]]++;
            }
        }

        Box nodeBox;
        for (int b = 0; b < nBins; b++)
            nodeBox.grow(binBox[0][b]);
        const float invArea = 1.0f / std::max(nodeBox.halfArea(), std::numeric_limits<float>::min());

        Split best;
        for (int a = 0; a < 3; a++) {
            if (!binning.usable(a))
                continue;
            // Sweep from the right: areas and counts of bins [b, nBins).
            float rightArea[kBins];
            std::uint32_t rightCount[kBins];
            Box acc;
            std::uint32_t n = 0;
            for (int b = nBins - 1; b > 0; b--) {
                acc.grow(binBox[a][b]);
                n += binCount[a][b];
                rightArea[b] = n ? acc.halfArea() : 0.0f;
                rightCount[b] = n;
            }
            // Sweep from the left and evaluate each plane b (between bins b-1 and b).
            Box leftAcc;
            std::uint32_t leftN = 0;
            for (int b = 1; b < nBins; b++) {
                leftAcc.grow(binBox[a][b - 1]);
                leftN += binCount[a][b - 1];
                if (leftN == 0 || rightCount[b] == 0)
                    continue;
                const float cost = kTraversalCost + kBlockCost * invArea *
                                                        (leftAcc.halfArea() * blocksFor(leftN) +
                                                         rightArea[b] * blocksFor(rightCount[b]));
                if (cost < best.m_Cost) {
                    best.m_Cost = cost;
                    best.m_Axis = a;
                    best.m_Bin = b;
                    best.m_Left = leftAcc;
                }
            }
        }
        if (best.m_Axis >= 0) {
            for (int b = best.m_Bin; b < nBins; b++)
                best.m_Right.grow(binBox[best.m_Axis][b]);
        }
        return best;
    }

    // Moves the triangles that go left to the front; returns where the right ones begin.
    // Bounds the centres of both sides on the way.
    std::uint32_t partition(const Task &task, const Split &split, Box &leftCentres, Box &rightCentres)
    {
        const Binning binning(task.m_Centres, task.m_End - task.m_Begin);
        std::uint32_t i = task.m_Begin, j = task.m_End;
        while (i < j) {
            int bin[4];
            binning.bins(m_Boxes[i], bin);
            if (bin[split.m_Axis] < split.m_Bin) {
                leftCentres.grow(centreOf(m_Boxes[i]));
                i++;
            } else {
                rightCentres.grow(centreOf(m_Boxes[i]));
                j--;
                std::swap(m_Boxes[i], m_Boxes[j]);
                std::swap(m_Index[i], m_Index[j]);
            }
        }
        return i;
    }

    void splitAtMedian(const Task &task, std::uint32_t middle)
    {
        int axis = 0;
        for (int a = 1; a < 3; a++)
            if (task.m_Centres.m_Hi[a] - task.m_Centres.m_Lo[a] > task.m_Centres.m_Hi[axis] - task.m_Centres.m_Lo[axis])
                axis = a;
        // Sort positions rather than boxes, then apply the order to both arrays.
        std::vector<std::uint32_t> order(task.m_End - task.m_Begin);
        for (std::uint32_t k = 0; k < order.size(); k++)
            order[k] = task.m_Begin + k;
        std::nth_element(order.begin(), order.begin() + (middle - task.m_Begin), order.end(),
                         [this, axis](std::uint32_t x, std::uint32_t y) {
                             return centreOf(m_Boxes[x]).m_Lo[axis] < centreOf(m_Boxes[y]).m_Lo[axis];
                         });
        std::vector<Box> boxes;
        std::vector<std::uint32_t> index;
        for (std::uint32_t k : order) {
            boxes.push_back(m_Boxes[k]);
            index.push_back(m_Index[k]);
        }
        std::copy(boxes.begin(), boxes.end(), m_Boxes.begin() + task.m_Begin);
        std::copy(index.begin(), index.end(), m_Index.begin() + task.m_Begin);
    }

    // The box of the range's triangles; grows centres by their centres.
    Box boundsOf(const Task &range, Box &centres) const
    {
        Box box;
        for (std::uint32_t i = range.m_Begin; i < range.m_End; i++) {
            box.grow(m_Boxes[i]);
            centres.grow(centreOf(m_Boxes[i]));
        }
        return box;
    }

    // The leaves' blocks in the order collapse() numbered them, then the thin
    // triangles' blocks.
    void writeBlocks()
    {
        const auto numThin = static_cast<std::uint32_t>(m_Thin.size());
        const std::size_t numBlocks = m_Leaves.size() + (numThin + kLanes - 1) / kLanes;
        m_Mesh.m_FirstThinBlock = static_cast<std::uint32_t>(m_Leaves.size());
        m_Mesh.m_NumTreeTriangles = m_Index.size();
        m_Mesh.m_NumThinTriangles = numThin;
        m_Mesh.m_Blocks.resize(numBlocks);
        for (std::size_t b = 0; b < m_Leaves.size(); b++) {
            // The triangles are read out of their own order: ask for those of a leaf
            // a few steps ahead, so that they are on their way from memory.
            constexpr std::size_t kAhead = 4;
            if (b + kAhead < m_Leaves.size())
                for (std::uint32_t i = 0; i < m_Nodes[m_Leaves[b + kAhead]].m_Count; i++)
                    prefetchForRead(&m_Mesh.m_Triangles[m_Index[m_Nodes[m_Leaves[b + kAhead]].m_First + i]]);
            const BinaryNode &leaf = m_Nodes[m_Leaves[b]];
            writeBlock(b, &m_Index[leaf.m_First], leaf.m_Count);
        }
        for (std::uint32_t k = 0; k < numThin; k += kLanes)
            writeBlock(m_Leaves.size() + k / kLanes, &m_Thin[k], std::min(kLanes, numThin - k));
    }

    // Block b: the triangles triangles[0 .. count-1] (indices into m_Triangles), the
    // unused lanes NaN.
    void writeBlock(std::size_t b, const std::uint32_t *triangles, std::uint32_t count)
    {
        constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();
        BvhLeafBlock &block = m_Mesh.m_Blocks[b];
        for (std::uint32_t lane = 0; lane < kLanes; lane++) {
            vec3 v0(kNaN), e1(kNaN), e2(kNaN);
            block.m_Triangle[lane] = BvhMesh::kNoTriangle;
            if (lane < count) {
                const Triangle &t = m_Mesh.m_Triangles[triangles[lane]];
                // The subtractions intersectTriangle makes.
                v0 = t.m_Vertices[0];
                e1 = t.m_Vertices[1] - v0;
                e2 = t.m_Vertices[2] - v0;
                block.m_Triangle[lane] = triangles[lane];
            }
            for (int a = 0; a < 3; a++) {
                block.m_V0[a][lane] = v0[a];
                block.m_E1[a][lane] = e1[a];
                block.m_E2[a][lane] = e2[a];
            }
        }
    }

    BvhMesh &m_Mesh;
    CacheAlignedVector<BinaryNode> m_Nodes; // the binary tree, m_Nodes[0] its root
    // Per triangle still to be placed, in the order of the leaves once built:
    CacheAlignedVector<Box> m_Boxes;           // its widened box
    CacheAlignedVector<std::uint32_t> m_Index; // its index in m_Mesh.m_Triangles
    std::vector<std::uint32_t> m_Thin;         // the thin triangles' indices
    std::vector<std::uint32_t> m_Leaves;       // the binary tree's leaves, in block order
};

BvhMesh::BvhMesh(std::vector<Triangle> triangles) : AcceleratedMesh(std::move(triangles))
{
    BvhBuilder(*this).build();
    m_Kernel = availableKernels().back();
}

std::size_t BvhMesh::memoryBytes() const
{
    return m_Nodes.size() * sizeof(BvhNode) + m_Blocks.size() * sizeof(BvhLeafBlock);
}
