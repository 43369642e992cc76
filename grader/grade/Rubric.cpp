#include "Rubric.h"

#include "RenderThresholds.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string visibility(const json &j, const std::string &where)
{
    const std::string v = j.value("visibility", "visible");
    if (v != "visible" && v != "hidden" && v != "after_due_date" && v != "after_published")
        throw std::runtime_error(where +
                                 ": visibility must be visible, hidden, after_due_date or "
                                 "after_published, not '" +
                                 v + "'");
    return v;
}

} // namespace

double Rubric::total() const
{
    double sum = 0;
    for (const auto &s : m_Suites)
        sum += s.m_Points;
    for (const auto &i : m_Images)
        sum += i.m_Points;
    return sum;
}

std::string referenceImageFor(const std::string &scenePath)
{
    return "grader/references/" + fs::path(scenePath).stem().string() + ".png";
}

Rubric loadRubric(const std::string &path)
{
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot read the rubric " + path);
    json j;
    try {
        j = json::parse(in);
    } catch (const json::exception &e) {
        throw std::runtime_error(path + ": not valid JSON: " + e.what());
    }
    Rubric r;
    try {
        for (const json &s : j.at("suites")) {
            RubricSuite suite{s.at("name"), s.value("title", s.at("name").get<std::string>()), s.at("points"),
                              visibility(s, path)};
            r.m_Suites.push_back(suite);
        }
        const json &images = j.at("images");
        r.m_Diff = renderThresholds();
        for (const json &s : images.at("scenes")) {
            RubricImage img;
            img.m_Scene = s.at("scene");
            img.m_Reference = referenceImageFor(img.m_Scene);
            img.m_Name = fs::path(img.m_Scene).stem().string();
            img.m_Points = s.at("points");
            const json &size = s.at("size");
            if (!size.is_array() || size.size() != 2 || !size[0].is_number_integer() || !size[1].is_number_integer() ||
                size[0].get<int>() < 1 || size[1].get<int>() < 1)
                throw std::runtime_error(path + ": " + img.m_Scene +
                                         ": size must be [width, height], two whole numbers of pixels");
            img.m_Width = size[0];
            img.m_Height = size[1];
            for (const RubricImage &other : r.m_Images)
                if (other.m_Name == img.m_Name)
                    throw std::runtime_error(path + ": two scenes are named " + img.m_Name +
                                             ": their references would be one file");
            img.m_Visibility = visibility(s, path);
            r.m_Images.push_back(img);
        }
    } catch (const json::exception &e) {
        throw std::runtime_error(path + ": " + e.what());
    }
    if (std::abs(r.total() - 100) > 1e-9)
        throw std::runtime_error(path + ": the points add up to " + std::to_string(r.total()) + ", not 100");
    return r;
}
