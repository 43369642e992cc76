#include "Messages.h"

#include <cmath>

#include "Feedback.h"

namespace hidden {

namespace {

using Row = MessageRow<Kind>;

// ---------------------------------------------------------------------------
// The texts: each kind in English and in Japanese, side by side.

const Row kTexts[] = {
    {Kind::Correct, {"", ""}},

    {Kind::CouldNotTest,
     {"{function}: could not test {what}. {parts}\nDetails: {details}",
      "{function}: {what} をテストできませんでした。{parts}\n詳細: {details}"}},
    {Kind::CouldNotTestError,
     {"{function}: could not test {what}: {error}", "{function}: {what} をテストできませんでした: {error}"}},
    {Kind::NotBuilt,
     {"Your code did not build, so this could not be tested (see the compiler's messages).",
      "コードがビルドできなかったため、テストできませんでした (コンパイラのメッセージを見てください)。"}},
    {Kind::Crashed,
     {"Your code crashed (for example: an array index out of range, a null pointer, or deleting something twice).",
      "コードが異常終了しました (配列の範囲外アクセス、ヌルポインタ、二重 delete など)。"}},

    {Kind::TimedOut,
     {"Your code took too long (an endless loop?).", "時間がかかりすぎました (無限ループになっていませんか?)。"}},
    {Kind::MemoryLimit, {"Your code used too much memory.", "メモリを使いすぎました。"}},
    {Kind::BadAnswer,
     {"The answer that came back from your code was damaged (is memory being overwritten?).",
      "コードから返ってきた答えが壊れていました (メモリを壊していませんか?)。"}},
    {Kind::SkippedAfterTimeoutInTest,
     {"{function}: {what} was not tested, because your code already took too long (an endless loop?) earlier in this "
      "test.",
      "{function}: {what} はテストしませんでした。このテストの前の入力で、すでに時間がかかりすぎていたためです "
      "(無限ループ?)。"}},

    {Kind::SkippedAfterTimeouts,
     {"{function}: {what} was not tested, because your code already took too long (an endless loop?) in several "
      "earlier tests.",
      "{function}: {what} はテストしませんでした。これまでのいくつかのテストで、すでに時間がかかりすぎていたためです "
      "(無限ループ?)。"}},

    {Kind::AnswerCount,
     {"{function}: for {what} {expected} answers were expected, {got} came back.",
      "{function}: {what} について {expected} 個の答えを期待しましたが、{got} 個返ってきました。"}},

    {Kind::MeshHitHeading, {"TriangleMesh::hit on {what}:\n", "TriangleMesh::hit のテスト: {what}:\n"}},
    {Kind::ShadowHitHeading, {"TriangleMesh::shadowHit on {what}:\n", "TriangleMesh::shadowHit のテスト: {what}:\n"}},
    {Kind::NormalsHeading,
     {"MeshLoader::computeSmoothNormals on {what} ({vertices} vertices, {triangles} triangles).\n",
      "MeshLoader::computeSmoothNormals: {what} (頂点 {vertices} 個、三角形 {triangles} 個)。\n"}},

    {Kind::TriangleHitHeading,
     {"Triangle::hit on {what}.\n  The triangle: m_Vertices {vertices}, m_Normals {normals}, m_Texcoords "
      "{texcoords}.\n",
      "Triangle::hit: {what}。\n  三角形: m_Vertices {vertices}、m_Normals {normals}、m_Texcoords {texcoords}。\n"}},

    {Kind::RaysWrong,
     {"\n  {wrong} of {total} rays were answered wrongly.",
      "\n  {total} 本のレイのうち {wrong} 本の結果が間違っています。"}},
    {Kind::ShadowRaysWrong,
     {"\n  {wrong} of {total} shadow rays were answered wrongly.",
      "\n  {total} 本のシャドウレイのうち {wrong} 本の結果が間違っています。"}},
    {Kind::NormalsWrong,
     {"\n  {wrong} of {total} vertex normals are wrong.",
      "\n  {total} 個の頂点法線のうち {wrong} 個が間違っています。"}},

    {Kind::ExpectedGot, {"Expected {expected}. Got {got}.", "期待される結果: {expected}。実際の結果: {got}。"}},
    {Kind::ListSeparator, {", ", "、"}},
    {Kind::AndMore, {"and {count} more", "ほか {count} 個"}},
    {Kind::Verbatim, {"{text}", "{text}"}},
    {Kind::RayValue, {"from {origin} in direction {direction}", "始点 {origin}、方向 {direction}"}},
    {Kind::QueryValue, {"ray {ray}, tmin = {tmin}, tmax = {tmax}", "レイ ({ray})、tmin = {tmin}、tmax = {tmax}"}},
    {Kind::NoUpperBound, {"1e30 (no limit)", "1e30 (上限なし)"}},
    {Kind::MissValue, {"false (no hit)", "false (交差なし)"}},
    {Kind::HitValue,
     {"true with t = {t}, hit point {point}, normal {normal}, texcoord {texcoord}, {material}",
      "true、t = {t}、交点 {point}、法線 {normal}、テクスチャ座標 {texcoord}、{material}"}},
    {Kind::NullMaterial, {"no material (m_pMaterial == nullptr)", "マテリアルなし (m_pMaterial == nullptr)"}},
    {Kind::ForeignMaterial,
     {"a material pointer that belongs to no triangle", "どの三角形のものでもないマテリアルのポインタ"}},
    {Kind::MaterialValue, {"material {id}", "マテリアル {id}"}},
    {Kind::TriangleValue, {"triangle {id} (m_Triangles[{pos}])", "三角形 {id} (m_Triangles[{pos}])"}},
    {Kind::TriangleAtValue, {"{triangle} at t = {t}", "t = {t} の {triangle}"}},
    {Kind::TriangleHitValue,
     {"the hit of {triangle}: t = {t}, hit point {point}, normal {normal}, texcoord {texcoord}, material {id}",
      "{triangle} との交差: t = {t}、交点 {point}、法線 {normal}、テクスチャ座標 {texcoord}、マテリアル {id}"}},

    {Kind::ExpectNoHit,
     {"false (no triangle is hit with tmin < t < tmax)", "false (tmin < t < tmax で交差する三角形はない)"}},
    {Kind::ExpectOneOf,
     {"the hit of one of {triangles} (they are hit at the same t, so either is right), with every field of the record "
      "from that one triangle",
      "{triangles} のどれか 1 つとの交差 (同じ t で交差するのでどれでもよい)。ただし record のすべての値がその 1 "
      "つの三角形のものであること"}},

    {Kind::ExpectGrazingMissOr,
     {"either false (the ray only grazes an edge) or {hit}", "false (レイが辺をかすめるだけなので) か {hit}"}},
    {Kind::ExpectMissOr, {"either false or {hit}", "false か {hit}"}},
    {Kind::WeightedNormal, {"m_Normals[{index}] by {weight}", "m_Normals[{index}] に {weight}"}},
    {Kind::VertexTriangle, {"triangle {index} = ({a}, {b}, {c})", "三角形 {index} = ({a}, {b}, {c})"}},
    {Kind::UsedByNone, {"used by no triangle", "どの三角形にも使われていない"}},
    {Kind::UsedByOne, {"used by 1 triangle: {list}", "1 個の三角形が使用: {list}"}},
    {Kind::UsedByMany, {"used by {count} triangles: {list}", "{count} 個の三角形が使用: {list}"}},

    {Kind::MeshMissedHit,
     {"{head} TriangleMesh::hit returned false although {triangle} is hit at t = {t}, inside (tmin, tmax). Test every "
      "triangle of m_Triangles with its hit function and return true when one of them was hit.",
      "{head}{triangle} と t = {t} (tmin と tmax の間) で交差するのに、TriangleMesh::hit が false "
      "を返しました。m_Triangles のすべての三角形を hit 関数で調べ、どれかと交差したら true を返しましょう。"}},

    {Kind::HitJustAfterTmin,
     {"That hit lies only {gap} after tmin, but inside the interval: does the code add an epsilon of its own to tmin? "
      "Pass tmin on as it is.",
      "その交点は tmin のわずか {gap} 後ですが、範囲の内側です。tmin に自分で epsilon を足していませんか? tmin "
      "はそのまま渡しましょう。"}},

    {Kind::HitJustBeforeTmax,
     {"That hit lies only {gap} before tmax, but inside the interval: does the code subtract an epsilon of its own "
      "from tmax? Pass tmax on as it is.",
      "その交点は tmax のわずか {gap} 手前ですが、範囲の内側です。tmax から自分で epsilon を引いていませんか? tmax "
      "はそのまま渡しましょう。"}},

    {Kind::MeshWrongFields,
     {"{head} The record is that of {triangle}, but {parts}.", "{head}{triangle} の record ですが、{parts}"},
     {"; ", ""}},
    {Kind::FieldUnset, {"record.{field} was never written", "record.{field} に値が入っていません。"}},
    {Kind::WrongT, {"t is {got} instead of {expected}", "t が {expected} ではなく {got} です。"}},
    {Kind::WrongHitPoint, {"the hit point is {got} instead of {expected}", "交点が {expected} ではなく {got} です。"}},
    {Kind::WrongNormal, {"the normal is {got} instead of {expected}", "法線が {expected} ではなく {got} です。"}},
    {Kind::WrongTexcoord,
     {"the texcoord is {got} instead of {expected}", "テクスチャ座標が {expected} ではなく {got} です。"}},
    {Kind::WrongMaterial,
     {"the material is {got} instead of material {expected}",
      "マテリアルが マテリアル {expected} ではなく {got} です。"}},
    {Kind::MixedRecord,
     {"Part of the record comes from {other}: copy the whole record of the nearest triangle (record = that triangle's "
      "HitRecord), not some fields of one triangle and some of another.",
      "record の一部が {other} のものになっています。一番手前の三角形の HitRecord をまるごと record にコピーしましょう "
      "(別々の三角形の値を混ぜないこと)。"}},

    {Kind::MeshUnknownMaterial,
     {"{head} The record's material is {material}: record.m_pMaterial must be the hit triangle's m_pMaterial (copy the "
      "whole record of the nearest hit).",
      "{head}record のマテリアルが {material} です。record.m_pMaterial は交差した三角形の m_pMaterial "
      "でなければなりません (一番手前の交差の record をまるごとコピーしましょう)。"}},

    {Kind::NothingToHit,
     {"No triangle is hit inside (tmin, tmax), so hit must return false.",
      "tmin と tmax の間で交差する三角形はないので、false を返すべきです。"}},
    {Kind::MeshNotCounted, {"{head} The record is that of {triangle}.", "{head}{triangle} の record です。"}},
    {Kind::NoArea,
     {"{^triangle} has no area or is parallel to the ray: it can never be hit.",
      "{triangle} は面積が 0 か、レイと平行なので、交差することはありません。"}},
    {Kind::PassesOutside,
     {"The ray passes outside {triangle} (it does not go through that triangle at all).",
      "レイは {triangle} の外側を通ります (その三角形を通っていません)。"}},
    {Kind::BehindOrigin,
     {"{^triangle} is behind the ray's origin (t = {t}), so it does not count.",
      "{triangle} はレイの始点より後ろ (t = {t}) なので数えません。"}},
    {Kind::NotAfterTmin,
     {"{^triangle} is at t = {t}, which is not greater than tmin = {tmin}, so it does not count (only tmin < t < tmax "
      "counts: pass tmin, and tmax or the nearest t so far, on to each triangle's hit).",
      "{triangle} は t = {t} で、tmin = {tmin} より大きくないので数えません (tmin < t < tmax だけが有効です。tmin "
      "と、tmax またはそれまでで一番近い t を、各三角形の hit に渡しましょう)。"}},

    {Kind::NotBeforeTmax,
     {"{^triangle} is at t = {t}, which is not less than tmax = {tmax}, so it does not count (only tmin < t < tmax "
      "counts: pass tmin, and tmax or the nearest t so far, on to each triangle's hit).",
      "{triangle} は t = {t} で、tmax = {tmax} より小さくないので数えません (tmin < t < tmax だけが有効です。tmin "
      "と、tmax またはそれまでで一番近い t を、各三角形の hit に渡しましょう)。"}},

    {Kind::ShadowNotAfterTmin,
     {"{^triangle} is at t = {t}, which is not greater than tmin = {tmin}, so it does not count (only tmin < t < tmax "
      "counts: pass tmin and tmax on to each triangle's shadowHit).",
      "{triangle} は t = {t} で、tmin = {tmin} より大きくないので数えません (tmin < t < tmax だけが有効です。tmin と "
      "tmax を各三角形の shadowHit に渡しましょう)。"}},

    {Kind::ShadowNotBeforeTmax,
     {"{^triangle} is at t = {t}, which is not less than tmax = {tmax} (the light), so it does not count (only tmin < "
      "t < tmax counts: pass tmin and tmax on to each triangle's shadowHit).",
      "{triangle} は t = {t} で、tmax = {tmax} (光源) より小さくないので数えません (tmin < t < tmax "
      "だけが有効です。tmin と tmax を各三角形の shadowHit に渡しましょう)。"}},

    {Kind::FartherThanNearest,
     {"{head} The record comes from {triangle} at t = {t}, farther than {nearest}.",
      "{head}record が {triangle} (t = {t}) のものですが、{nearest} の方が手前です。"}},
    {Kind::OnlyTFromNearest,
     {"{head} t is that of the nearest triangle, {nearest}, but the other fields come from {triangle}: when a nearer "
      "hit is found, copy its whole record.",
      "{head}t は一番手前の {nearest} のものですが、ほかの値は {triangle} "
      "のものです。より手前の交差が見つかったら、その record をまるごとコピーしましょう。"}},

    {Kind::LastHitOverwrites,
     {"{head} The record comes from {triangle} at t = {t}, the LAST triangle in m_Triangles that the ray hits, not "
      "from the nearest one ({nearest}): it seems that every hit overwrites `record`. Copy a hit into record only when "
      "its t is smaller than the nearest t found so far.",
      "{head}record が一番手前の {nearest} ではなく、{triangle} (t = {t}) のものです。これは m_Triangles "
      "の中でレイが交差する「最後の」三角形です。交差するたびに record を上書きしているようです。それまでで一番近い t "
      "より小さいときだけ record を更新しましょう。"}},

    {Kind::StopsAtFirstHit,
     {"{head} The record comes from {triangle} at t = {t}, the FIRST triangle in m_Triangles that the ray hits, not "
      "from the nearest one ({nearest}): it seems the loop stops at the first hit. Test every triangle and keep the "
      "nearest hit.",
      "{head}record が一番手前の {nearest} ではなく、{triangle} (t = {t}) のものです。これは m_Triangles "
      "の中でレイが交差する「最初の」三角形です。最初の交差でループを抜けているようです。すべての三角形を調べて、一番手"
      "前の交差を残しましょう。"}},

    {Kind::NotTheNearest,
     {"{head} The record comes from {triangle} at t = {t}, which is farther than {nearest}: keep the hit with the "
      "smallest t.",
      "{head}record が {triangle} (t = {t}) のものですが、{nearest} の方が手前です。t "
      "が一番小さい交差を残しましょう。"}},

    {Kind::ShadowMissedBlocker,
     {"Expected true ({parts}); got false. Return true as soon as one triangle's shadowHit (or hit) finds a blocker "
      "with tmin < t < tmax.",
      "期待される結果: true ({parts})。実際の結果: false。どれか 1 つの三角形の shadowHit (または hit) が tmin < t < "
      "tmax で遮ったら、すぐに true を返しましょう。"}},

    {Kind::BlocksAt, {"{triangle} blocks it at t = {t}", "{triangle} が t = {t} で遮っています"}},
    {Kind::ShadowFalseBlocker,
     {"Expected false ({parts}); got true.", "期待される結果: false ({parts})。実際の結果: true。"}},
    {Kind::NothingOnTheRay,
     {"no triangle lies on the ray with tmin < t < tmax", "tmin < t < tmax の範囲でレイ上にある三角形はありません"}},

    {Kind::WrongVertexNormal,
     {"vertex {vertex} {position} ({users}): expected normal {expected}, got {got}.",
      "頂点 {vertex} {position} ({users}): 期待される法線 {expected}、実際の結果 {got}。"}},
    {Kind::NormalNotANumber,
     {"It is not a number (NaN or infinite): a vector of length 0 was normalised. When the sum has length 0 (a vertex "
      "no triangle uses, or only zero-area triangles), store (0,0,0).",
      "数値ではありません (NaN か無限大)。長さ 0 のベクトルを正規化しています。和の長さが 0 のとき "
      "(どの三角形にも使われない頂点や、面積 0 の三角形だけの頂点) は (0,0,0) にしましょう。"}},

    {Kind::NormalMustStayZero,
     {"This vertex is used by no triangle with an area, so its normal must stay (0,0,0).",
      "この頂点は面積のある三角形に使われていないので、法線は (0,0,0) のままでなければなりません。"}},
    {Kind::NormalNotWritten,
     {"It is (0,0,0): nothing was written to normals[v] for a vertex that triangles use.",
      "(0,0,0) です。三角形に使われている頂点なのに normals[v] に何も書かれていません。"}},
    {Kind::NormalReversed,
     {"It points the opposite way: the face normal is (v1 - v0) x (v2 - v0) with the vertices in the order tris[3*i], "
      "tris[3*i+1], tris[3*i+2] (counter-clockwise seen from outside).",
      "向きが逆です。面の法線は (v1 - v0) × (v2 - v0) で、頂点の順は tris[3*i], tris[3*i+1], tris[3*i+2] "
      "(外から見て反時計回り) です。"}},

    {Kind::SumNotNormalised,
     {"Its direction is right but its length is {length}: normalise the sum.",
      "向きは正しいのですが長さが {length} です。和を正規化しましょう。"}},
    {Kind::NormalWrongLengthAndDirection,
     {"It is not of length 1 (length {length}), and its direction is wrong too.",
      "長さが 1 ではなく ({length})、向きも違います。"}},
    {Kind::UnweightedAverage,
     {"This is the plain average of the UNIT face normals. The handout asks for the area-weighted average (eq. 5): add "
      "up the unnormalised cross products (v1 - v0) x (v2 - v0), whose length is twice the area, and normalise only "
      "the sum.",
      "これは単位面法線の単純平均です。課題は面積による加重平均 (式 5) です。正規化しない外積 (v1 - v0) × (v2 - v0) "
      "(長さが面積の 2 倍) を足し合わせ、和だけを正規化しましょう。"}},

    {Kind::NormalOfOneTriangle,
     {"It is the normal of just one of the triangles that use this vertex (triangle {index}): add the face normals of "
      "ALL its triangles (vertexFace[v]) instead of overwriting.",
      "この頂点を使う三角形のうち 1 つ (三角形 {index}) の法線だけになっています。上書きせず、すべての三角形 "
      "(vertexFace[v]) の面法線を足し合わせましょう。"}},

    {Kind::CheckTriangleVertices,
     {"Check which vertices each triangle uses: triangle i is tris[3*i], tris[3*i+1], tris[3*i+2], and every one of "
      "its three vertices gets its face normal.",
      "各三角形の頂点を確認しましょう: 三角形 i は tris[3*i], tris[3*i+1], tris[3*i+2] で、その 3 "
      "頂点すべてに面法線を足します。"}},

    {Kind::TriangleUnexpectedHit,
     {"Expected false (the ray does not hit the triangle with tmin < t < tmax; it meets its plane at t = {t} with "
      "{weights}). Got {got}. Keep the framework's test at the top of Triangle::hit: return false when "
      "intersectTriangle finds no hit.",
      "期待される結果: false (tmin < t < tmax で三角形と交差しない。平面とは t = {t}、{weights} で交わる)。実際の結果: "
      "{got}。Triangle::hit の最初にある交差判定 (intersectTriangle が false なら false を返す) "
      "はそのままにしましょう。"}},

    {Kind::TriangleMissedHit,
     {"Expected a hit at t = {t} ({weights}); got false.",
      "t = {t} ({weights}) での交差を期待しましたが、false が返りました。"}},
    {Kind::TriangleWrongFields,
     {"The hit point has barycentric coordinates {weights}. Got {got}, but {parts}.",
      "交点の重心座標は {weights} です。実際の結果は {got} ですが、{parts}です。"},
     {"; ", "、"}},
    {Kind::TShouldBe, {"t should be {expected}", "t は {expected} のはず"}},
    {Kind::HitPointShouldBe, {"the hit point should be {expected}", "交点は {expected} のはず"}},
    {Kind::MaterialShouldBe,
     {"the material should be material {expected}", "マテリアルは マテリアル {expected} のはず"}},
    {Kind::NormalShouldBe, {"the normal should be {expected}", "法線は {expected} のはず"}},
    {Kind::TexcoordShouldBe, {"the texcoord should be {expected}", "テクスチャ座標は {expected} のはず"}},
    {Kind::KeepFrameworkLines,
     {"Keep the framework's lines that set m_ParamT, m_HitPos and m_pMaterial as they are.",
      "m_ParamT、m_HitPos、m_pMaterial を設定するフレームワークの行はそのままにしましょう。"}},

    {Kind::NormalNotInterpolated,
     {"The normal is m_Normals[{index}], not interpolated: use eq. (6), normalize(alpha * m_Normals[0] + beta * "
      "m_Normals[1] + gamma * m_Normals[2]).",
      "法線が補間されずに m_Normals[{index}] のままです。式 (6) normalize(alpha * m_Normals[0] + beta * m_Normals[1] + "
      "gamma * m_Normals[2]) を使いましょう。"}},

    {Kind::InterpolatedNotNormalised,
     {"The direction is right but the length is {length}: normalise the interpolated normal (eq. 6 divides by its "
      "length).",
      "向きは正しいのですが長さが {length} です。補間した法線を正規化しましょう (式 6 では長さで割っています)。"}},

    {Kind::InterpolatedReversed,
     {"It points the opposite way: do not flip the interpolated normal.",
      "向きが逆です。補間した法線を反転しないでください。"}},
    {Kind::NormalWeightsOrder,
     {"The weights are in the wrong order: it seems you weighted {order}. alpha belongs to v0 (m_Normals[0]), beta to "
      "v1 (m_Normals[1]), gamma to v2 (m_Normals[2]).",
      "重みの順番が違います。{order} を掛けているようです。alpha は v0 (m_Normals[0])、beta は v1 "
      "(m_Normals[1])、gamma は v2 (m_Normals[2]) の重みです。"}},

    {Kind::TexcoordNotInterpolated,
     {"The texcoord is m_Texcoords[{index}], not interpolated: use alpha * m_Texcoords[0] + beta * m_Texcoords[1] + "
      "gamma * m_Texcoords[2].",
      "テクスチャ座標が補間されずに m_Texcoords[{index}] のままです。alpha * m_Texcoords[0] + beta * m_Texcoords[1] + "
      "gamma * m_Texcoords[2] を使いましょう。"}},

    {Kind::TexcoordWeightsOrder,
     {"The texcoord weights are in the wrong order: alpha belongs to m_Texcoords[0], beta to m_Texcoords[1], gamma to "
      "m_Texcoords[2].",
      "テクスチャ座標の重みの順番が違います。alpha は m_Texcoords[0]、beta は m_Texcoords[1]、gamma は m_Texcoords[2] "
      "の重みです。"}},
};

// ---------------------------------------------------------------------------
// Writing values

std::string phrase(Kind kind, Lang lang, const MessageValues &values = {})
{
    const char *pattern = messagePattern(kind, lang);
    return pattern ? fillIn(pattern, values) : std::string();
}

std::string listOf(const std::vector<std::string> &items, Lang lang)
{
    std::string s;
    for (size_t i = 0; i < items.size(); i++)
        s += (i ? phrase(Kind::ListSeparator, lang) : "") + items[i];
    return s;
}

// Japanese puts no space after its full stop "。".
bool endsWithFullStop(const std::string &text)
{
    const std::string stop = "。";
    return text.size() >= stop.size() && text.compare(text.size() - stop.size(), stop.size(), stop) == 0;
}

const char *const kWeightName[3] = {"alpha", "beta", "gamma"};

struct Writer
{
    Lang m_Lang;

    std::string operator()(std::monostate) const { return ""; }
    std::string operator()(Real x) const { return num(x); }
    std::string operator()(int i) const { return std::to_string(i); }
    std::string operator()(const std::string &s) const { return s; }
    std::string operator()(const vec2 &v) const { return str(v); }
    std::string operator()(const vec3 &v) const { return str(v); }
    std::string operator()(const RayQuery &q) const
    {
        const std::string ray = phrase(Kind::RayValue, m_Lang,
                                       {{"origin", str(q.m_Ray.m_Origin)}, {"direction", str(q.m_Ray.m_Direction)}});
        // The tests write "no upper bound" as 1e30.
        const std::string tmax = q.m_Tmax >= 1e29 ? phrase(Kind::NoUpperBound, m_Lang) : num(q.m_Tmax);
        return phrase(Kind::QueryValue, m_Lang, {{"ray", ray}, {"tmin", num(q.m_Tmin)}, {"tmax", tmax}});
    }
    std::string operator()(const HitAnswer &a) const
    {
        if (!a.m_Hit)
            return phrase(Kind::MissValue, m_Lang);
        return phrase(Kind::HitValue, m_Lang,
                      {{"t", num(a.m_ParamT)},
                       {"point", str(a.m_HitPos)},
                       {"normal", str(a.m_Normal)},
                       {"texcoord", str(a.m_Texcoord)},
                       {"material", (*this)(Material{a.m_Material})}});
    }
    std::string operator()(const Material &m) const
    {
        if (m.m_Id == HitAnswer::kNullMaterial)
            return phrase(Kind::NullMaterial, m_Lang);
        if (m.m_Id == HitAnswer::kForeignMaterial)
            return phrase(Kind::ForeignMaterial, m_Lang);
        return phrase(Kind::MaterialValue, m_Lang, {{"id", std::to_string(m.m_Id)}});
    }
    std::string operator()(const TriangleRef &t) const
    {
        return phrase(Kind::TriangleValue, m_Lang, {{"id", std::to_string(t.m_Id)}, {"pos", std::to_string(t.m_Pos)}});
    }
    std::string operator()(const TriangleAt &t) const
    {
        return phrase(Kind::TriangleAtValue, m_Lang, {{"triangle", (*this)(t.m_Triangle)}, {"t", num(t.m_T)}});
    }
    std::string operator()(const TriangleHit &h) const
    {
        return phrase(Kind::TriangleHitValue, m_Lang,
                      {{"triangle", (*this)(h.m_Triangle)},
                       {"t", num(h.m_T)},
                       {"point", str(h.m_Point)},
                       {"normal", str(h.m_Normal)},
                       {"texcoord", str(h.m_Texcoord)},
                       {"id", std::to_string(h.m_Triangle.m_Id)}});
    }
    std::string operator()(const MeshExpectation &e) const
    {
        if (e.m_Hits.empty())
            return phrase(Kind::ExpectNoHit, m_Lang);
        std::string hit = (*this)(e.m_Hits[0]);
        if (e.m_Hits.size() > 1) {
            std::vector<std::string> names;
            for (const TriangleHit &h : e.m_Hits)
                names.push_back((*this)(h.m_Triangle) + " (t = " + num(h.m_T) + ")");
            hit = phrase(Kind::ExpectOneOf, m_Lang, {{"triangles", listOf(names, m_Lang)}});
        }
        if (!e.m_MissOk)
            return hit;
        return phrase(e.m_Hits.size() == 1 ? Kind::ExpectGrazingMissOr : Kind::ExpectMissOr, m_Lang, {{"hit", hit}});
    }
    std::string operator()(const Weights &w) const
    {
        return "alpha = " + num(w.m_W[0]) + ", beta = " + num(w.m_W[1]) + ", gamma = " + num(w.m_W[2]);
    }
    std::string operator()(const WeightOrder &o) const
    {
        std::vector<std::string> items;
        for (int i = 0; i < 3; i++)
            items.push_back(phrase(Kind::WeightedNormal, m_Lang,
                                   {{"index", std::to_string(i)}, {"weight", kWeightName[o.m_Perm[i]]}}));
        return listOf(items, m_Lang);
    }
    std::string operator()(const VertexUsers &u) const
    {
        std::vector<std::string> items;
        for (const auto &t : u.m_First)
            items.push_back(phrase(Kind::VertexTriangle, m_Lang,
                                   {{"index", std::to_string(t[0])},
                                    {"a", std::to_string(t[1])},
                                    {"b", std::to_string(t[2])},
                                    {"c", std::to_string(t[3])}}));
        if (u.m_Count > u.m_First.size())
            items.push_back(phrase(Kind::AndMore, m_Lang, {{"count", std::to_string(u.m_Count - u.m_First.size())}}));
        if (u.m_Count == 0)
            return phrase(Kind::UsedByNone, m_Lang);
        return phrase(u.m_Count == 1 ? Kind::UsedByOne : Kind::UsedByMany, m_Lang,
                      {{"count", std::to_string(u.m_Count)}, {"list", listOf(items, m_Lang)}});
    }
};

} // namespace

const char *messagePattern(Kind kind, Lang lang)
{
    const Row *row = rowOf(kTexts, kind);
    return row ? patternIn(row->m_Text, lang) : nullptr;
}

std::string written(const Value &value, Lang lang) { return std::visit(Writer{lang}, value); }

std::string messageText(const Diagnosis &d, Lang lang)
{
    const Row *row = rowOf(kTexts, d.m_Kind);
    if (d.correct() || row == nullptr)
        return "";
    MessageValues values = {{"expected", written(d.m_Expected, lang)}, {"got", written(d.m_Got, lang)}};
    for (const auto &v : d.m_Values)
        values.emplace_back(v.first, written(v.second, lang));
    std::string parts;
    for (size_t i = 0; i < d.m_Parts.size(); i++)
        parts += (i ? patternIn(row->m_Join, lang) : "") + messageText(d.m_Parts[i], lang);
    values.emplace_back("parts", parts);
    values.emplace_back("head", phrase(Kind::ExpectedGot, lang, values));
    std::string text = fillIn(patternIn(row->m_Text, lang), values);
    for (const Diagnosis &hint : d.m_Hints)
        text += (endsWithFullStop(text) ? "" : " ") + messageText(hint, lang);
    return text;
}

} // namespace hidden
