// 課題 1: TriangleMesh::hit と TriangleMesh::shadowHit (総当りによる交差判定)
// Assignment 1: TriangleMesh::hit and TriangleMesh::shadowHit (brute force)
#include "geometry/TriangleMesh.h"

bool TriangleMesh::hit(const Ray &r, Real tmin, Real tmax, HitRecord &record) const
{
    // BEGIN ASSIGNMENT TriangleMesh::hit
    // TODO: 配列 m_Triangles のすべての三角形と交差判定し、一番手前の交点を返そう。
    //       Test every triangle in m_Triangles and return the nearest hit.
    //
    // 交点でのレイのパラメータを記録する変数を用意;
    //     (make a variable that records the ray parameter of the nearest hit so far)
    // for (配列 m_Triangles に含まれるすべての三角形) {
    //     (for every triangle in m_Triangles)
    //     三角形の hit 関数を呼び出してレイと交差するか検査;
    //         (call the triangle's hit function to test whether the ray hits it)
    //     if (レイが交差 && すでに記録したレイのパラメータよりも値が小さい (より手前)) {
    //         (if it hits and its parameter is smaller (nearer) than the one recorded)
    //         レイのパラメータを更新;
    //             (update the recorded parameter)
    //         交点での情報を record に記録;
    //             (store the information of this hit in record)
    //     }
    // }
    // 交点が見つかったかどうかを return;
    //     (return whether a hit was found)
    //
    // ヒント: RecursiveRayTracer::traceRec の物体のループと同じ方針です。
    // Hint: the same plan as the loop over objects in RecursiveRayTracer::traceRec.
    (void)r;
    (void)tmin;
    (void)tmax;
    (void)record;
    return false;
    // END ASSIGNMENT TriangleMesh::hit
}

bool TriangleMesh::shadowHit(const Ray &r, Real tmin, Real tmax) const
{
    // BEGIN ASSIGNMENT TriangleMesh::shadowHit
    // TODO: どれか 1 つの三角形がレイを (tmin, tmax) の範囲で遮れば、すぐに true を返そう。
    //       Return true as soon as any triangle blocks the ray inside (tmin, tmax).
    //
    // for (配列 m_Triangles に含まれるすべての三角形) {
    //     (for every triangle in m_Triangles)
    //     三角形の shadowHit 関数でレイを遮るか検査し、遮れば return true;
    //         (test it with the triangle's shadowHit function; if it blocks, return true)
    // }
    // return false;  (一番手前を探す必要はない / no need to find the nearest)
    (void)r;
    (void)tmin;
    (void)tmax;
    return false;
    // END ASSIGNMENT TriangleMesh::shadowHit
}
