// The language switch (Language.h) and the hidden tests' message tables (Messages.cpp):
// every kind has its words in both languages, the two quote the same values, and the
// values are written in.
#include <gtest/gtest.h>

#include <optional>
#include <set>
#include <string>

#include "Messages.h"
#include "core/Platform.h"

using namespace hidden;

namespace {

std::vector<Kind> allKinds()
{
    std::vector<Kind> kinds;
    for (int k = int(Kind::Correct) + 1; k < int(Kind::Count); k++)
        kinds.push_back(Kind(k));
    return kinds;
}

// The pattern, "" where there is none (EveryKindHasWordsInBothLanguages says so).
std::string patternOf(Kind kind, Lang lang)
{
    const char *pattern = messagePattern(kind, lang);
    return pattern ? pattern : "";
}

// The names a pattern quotes ("{^name}" counts as "name").
std::set<std::string> namesIn(const std::string &pattern)
{
    std::set<std::string> names;
    for (size_t open = pattern.find('{'); open != std::string::npos; open = pattern.find('{', open + 1)) {
        const size_t close = pattern.find('}', open);
        std::string name = pattern.substr(open + 1, close - open - 1);
        names.insert(name[0] == '^' ? name.substr(1) : name);
    }
    return names;
}

// True when text holds a character of the Japanese scripts or their punctuation
// (U+3000 to U+9FFF, full-width forms U+FF00 to U+FFEF): UTF-8 lead bytes E3 to E9, EF.
bool hasJapanese(const std::string &text)
{
    for (unsigned char c : text)
        if ((c >= 0xE3 && c <= 0xE9) || c == 0xEF)
            return true;
    return false;
}

// A diagnosis of this kind in which every name its pattern quotes has a value of its own
// ("<name>"), and {parts} is one part, so that each can be looked for in the text.
Diagnosis withEveryValue(Kind kind)
{
    Diagnosis d(kind);
    d.expected(std::string("<expected>")).got(std::string("<got>"));
    std::set<std::string> names;
    for (Lang lang : kAllLangs)
        for (const std::string &n : namesIn(patternOf(kind, lang)))
            names.insert(n);
    for (const std::string &n : names)
        if (n != "expected" && n != "got" && n != "parts" && n != "head")
            d.with(n, "<" + n + ">");
    d.part(Diagnosis(Kind::Verbatim).with("text", std::string("<part>")));
    return d;
}

class Environment
{
public:
    Environment(const char *raylabLang, const char *lang)
    {
        set("RAYLAB_LANG", raylabLang, m_SavedRaylabLang);
        set("LANG", lang, m_SavedLang);
    }
    ~Environment()
    {
        restore("RAYLAB_LANG", m_SavedRaylabLang);
        restore("LANG", m_SavedLang);
    }

private:
    static void set(const char *name, const char *value, std::optional<std::string> &saved)
    {
        saved = platform::environmentVariable(name);
        const std::string v = value ? value : "";
        platform::setEnvironment(name, value ? &v : nullptr);
    }
    static void restore(const char *name, const std::optional<std::string> &saved)
    {
        platform::setEnvironment(name, saved ? &*saved : nullptr);
    }
    std::optional<std::string> m_SavedRaylabLang, m_SavedLang;
};

} // namespace

TEST(Language, ParsesOnlyTheTwoCodes)
{
    Lang lang = Lang::En;
    EXPECT_TRUE(parseLang("ja", lang));
    EXPECT_EQ(lang, Lang::Ja);
    EXPECT_TRUE(parseLang("en", lang));
    EXPECT_EQ(lang, Lang::En);
    EXPECT_FALSE(parseLang("JA", lang));
    EXPECT_FALSE(parseLang("ja_JP", lang));
    EXPECT_FALSE(parseLang("", lang));
    EXPECT_EQ(lang, Lang::En); // left as it was
    EXPECT_STREQ(langCode(Lang::Ja), "ja");
    EXPECT_STREQ(langCode(Lang::En), "en");
}

TEST(Language, RaylabLangComesFirstThenLang)
{
    {
        const Environment e("ja", "en_US.UTF-8");
        EXPECT_EQ(langFromEnvironment(), Lang::Ja);
    }
    {
        const Environment e("en", "ja_JP.UTF-8");
        EXPECT_EQ(langFromEnvironment(), Lang::En);
    }
    {
        const Environment e(nullptr, "ja_JP.UTF-8");
        EXPECT_EQ(langFromEnvironment(), Lang::Ja);
    }
    {
        const Environment e("fr", "C.UTF-8"); // not a language of ours: as if unset
        EXPECT_EQ(langFromEnvironment(), Lang::En);
    }
    {
        const Environment e(nullptr, nullptr);
        EXPECT_EQ(langFromEnvironment(), Lang::En);
    }
}

TEST(Language, FillInReplacesNamesCapitalisesAndLeavesUnknownOnes)
{
    EXPECT_EQ(fillIn("t is {got} instead of {expected}", {{"expected", "1"}, {"got", "2"}}), "t is 2 instead of 1");
    EXPECT_EQ(fillIn("{^name} is here; {name} too", {{"name", "triangle 3"}}), "Triangle 3 is here; triangle 3 too");
    EXPECT_EQ(fillIn("{missing} and {", {}), "{missing} and {");
    EXPECT_EQ(fillIn("{a}{a}", {{"a", "{a}"}}), "{a}{a}"); // a value is not filled in again
}

TEST(Messages, EveryKindHasWordsInBothLanguages)
{
    for (Kind kind : allKinds())
        for (Lang lang : kAllLangs) {
            const char *pattern = messagePattern(kind, lang);
            ASSERT_NE(pattern, nullptr) << "kind " << int(kind) << " has no " << langCode(lang) << " text";
            EXPECT_NE(std::string(pattern), "") << "kind " << int(kind) << ", " << langCode(lang);
        }
}

TEST(Messages, BothLanguagesQuoteTheSameValues)
{
    for (Kind kind : allKinds())
        EXPECT_EQ(namesIn(patternOf(kind, Lang::En)), namesIn(patternOf(kind, Lang::Ja)))
            << "kind " << int(kind) << ": " << patternOf(kind, Lang::En);
}

TEST(Messages, JapaneseTextIsJapaneseAndEnglishTextIsNot)
{
    for (Kind kind : allKinds()) {
        const Diagnosis d = withEveryValue(kind);
        const std::string ja = messageText(d, Lang::Ja), en = messageText(d, Lang::En);
        // Verbatim only quotes words a test gives, already in the student's language.
        if (kind != Kind::Verbatim) {
            EXPECT_TRUE(hasJapanese(ja)) << "kind " << int(kind) << ": " << ja;
        }
        EXPECT_FALSE(hasJapanese(en)) << "kind " << int(kind) << ": " << en;
    }
}

TEST(Messages, EveryValueIsWrittenIn)
{
    for (Kind kind : allKinds())
        for (Lang lang : kAllLangs) {
            const Diagnosis d = withEveryValue(kind);
            const std::string text = messageText(d, lang);
            const std::set<std::string> names = namesIn(patternOf(kind, lang));
            for (const std::string &name : names) {
                const std::string value = name == "parts" ? "<part>" : name == "head" ? "<expected>" : "<" + name + ">";
                EXPECT_NE(text.find(value), std::string::npos)
                    << "kind " << int(kind) << " (" << langCode(lang) << "): no " << value << " in " << text;
            }
            EXPECT_EQ(text.find_first_of("{}"), std::string::npos) << "kind " << int(kind) << ": " << text;
        }
}

TEST(Messages, HintsFollowTheTextAndPartsAreJoinedPerLanguage)
{
    Diagnosis d(Kind::TriangleWrongFields);
    d.with("weights", Weights{{0.25, 0.25, 0.5}}).got(HitAnswer());
    d.part(Diagnosis(Kind::TShouldBe).expected(Real(2))).part(Diagnosis(Kind::NormalShouldBe).expected(vec3(0, 0, 1)));
    d.hint(Diagnosis(Kind::InterpolatedReversed));
    EXPECT_EQ(messageText(d, Lang::En),
              "The hit point has barycentric coordinates alpha = 0.25, beta = 0.25, gamma = 0.5. Got false (no hit), "
              "but t should be 2; the normal should be (0, 0, 1). It points the opposite way: do not flip the "
              "interpolated normal.");
    EXPECT_EQ(messageText(d, Lang::Ja),
              "交点の重心座標は alpha = 0.25, beta = 0.25, gamma = 0.5 です。実際の結果は false (交差なし) ですが、"
              "t は 2 のはず、法線は (0, 0, 1) のはずです。向きが逆です。補間した法線を反転しないでください。");
    EXPECT_EQ(messageText(Diagnosis(), Lang::En), "");
}

TEST(Messages, ValuesAreWrittenInTheReadersLanguage)
{
    HitAnswer hit;
    hit.m_Hit = true;
    hit.m_ParamT = 2;
    hit.m_HitPos = vec3(0.25, 0.25, -2);
    hit.m_Normal = vec3(0, 0, 1);
    hit.m_Texcoord = vec2(0.5, 1);
    hit.m_Material = HitAnswer::kNullMaterial;
    EXPECT_EQ(written(hit, Lang::En), "true with t = 2, hit point (0.25, 0.25, -2), normal (0, 0, 1), texcoord "
                                      "(0.5, 1), no material (m_pMaterial == nullptr)");
    EXPECT_EQ(written(hit, Lang::Ja), "true、t = 2、交点 (0.25, 0.25, -2)、法線 (0, 0, 1)、テクスチャ座標 (0.5, 1)、"
                                      "マテリアルなし (m_pMaterial == nullptr)");
    RayQuery q;
    q.m_Ray = Ray(vec3(0, 0, 1), vec3(0, 0, -1));
    q.m_Tmin = 1e-6;
    EXPECT_EQ(written(q, Lang::En), "ray from (0, 0, 1) in direction (0, 0, -1), tmin = 1e-06, tmax = 1e30 (no limit)");
    EXPECT_EQ(written(q, Lang::Ja), "レイ (始点 (0, 0, 1)、方向 (0, 0, -1))、tmin = 1e-06、tmax = 1e30 (上限なし)");
    q.m_Tmax = 0.5;
    EXPECT_EQ(written(q, Lang::En), "ray from (0, 0, 1) in direction (0, 0, -1), tmin = 1e-06, tmax = 0.5");

    TriangleHit h{{3, 1}, 2, vec3(0, 0, -2), vec3(0, 0, 1), vec2(0.004, 0.502)};
    EXPECT_EQ(written(MeshExpectation{true, {h}}, Lang::En),
              "either false (the ray only grazes an edge) or the hit of triangle 3 (m_Triangles[1]): t = 2, hit point "
              "(0, 0, -2), normal (0, 0, 1), texcoord (0.004, 0.502), material 3");
    TriangleHit other{{4, 0}, 2, vec3(0, 0, -2), vec3(0, 0, -1), vec2(0.005, 0.5025)};
    EXPECT_EQ(written(MeshExpectation{false, {h, other}}, Lang::Ja),
              "三角形 3 (m_Triangles[1]) (t = 2)、三角形 4 (m_Triangles[0]) (t = 2) のどれか 1 つとの交差 (同じ t "
              "で交差するのでどれでもよい)。ただし record のすべての値がその 1 つの三角形のものであること");
    EXPECT_EQ(written(MeshExpectation{}, Lang::En), "false (no triangle is hit with tmin < t < tmax)");

    VertexUsers users{6, {{0, 0, 1, 2}, {1, 0, 2, 3}, {2, 0, 3, 4}, {3, 0, 4, 5}}};
    EXPECT_EQ(written(users, Lang::En), "used by 6 triangles: triangle 0 = (0, 1, 2), triangle 1 = (0, 2, 3), "
                                        "triangle 2 = (0, 3, 4), triangle 3 = (0, 4, 5), and 2 more");
    EXPECT_EQ(written(VertexUsers{1, {{5, 7, 8, 9}}}, Lang::Ja), "1 個の三角形が使用: 三角形 5 = (7, 8, 9)");
    EXPECT_EQ(written(VertexUsers{}, Lang::En), "used by no triangle");
    EXPECT_EQ(written(WeightOrder{{1, 0, 2}}, Lang::En),
              "m_Normals[0] by beta, m_Normals[1] by alpha, m_Normals[2] by gamma");
    EXPECT_EQ(written(Material{HitAnswer::kForeignMaterial}, Lang::Ja), "どの三角形のものでもないマテリアルのポインタ");
    EXPECT_EQ(written(Real(std::nan("")), Lang::En), "NaN");
}

TEST(Messages, SentencesStartWithACapitalInEnglish)
{
    const Diagnosis d = Diagnosis(Kind::NoArea).with("triangle", TriangleRef{2, 0});
    EXPECT_EQ(messageText(d, Lang::En), "Triangle 2 (m_Triangles[0]) has no area or is parallel to the ray: it can "
                                        "never be hit.");
    EXPECT_EQ(messageText(d, Lang::Ja),
              "三角形 2 (m_Triangles[0]) は面積が 0 か、レイと平行なので、交差することはありません。");
}
