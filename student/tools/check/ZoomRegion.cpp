#include "ZoomRegion.h"

#include <algorithm>
#include <array>
#include <cstdlib>

namespace {

constexpr int kSteps = 1024;

struct HeatTable
{
    std::array<Rgb8, kSteps + 1> m_Colours;
    HeatTable()
    {
        for (int k = 0; k <= kSteps; k++)
            m_Colours[k] = heatMapColour(double(k) / kSteps);
    }
};

} // namespace

double differenceOfHeatColour(Rgb8 colour)
{
    const bool forgiven =
        colour.r == kForgivenColour.r && colour.g == kForgivenColour.g && colour.b == kForgivenColour.b;
    if (forgiven || (colour.r == 0 && colour.g == 0 && colour.b == 0))
        return 0;
    static const HeatTable table;
    int best = 0, bestDistance = 1 << 30;
    for (int k = 0; k <= kSteps; k++) {
        const Rgb8 &c = table.m_Colours[k];
        const int distance = std::abs(c.r - colour.r) + std::abs(c.g - colour.g) + std::abs(c.b - colour.b);
        if (distance < bestDistance) {
            best = k;
            bestDistance = distance;
        }
    }
    return double(best) / kSteps;
}

int zoomSide(int width, int height) { return std::max(16, std::min(width, height) / 8); }

ZoomRegion worstRegion(const RgbImage &heatMap, int side)
{
    ZoomRegion region;
    const int w = heatMap.m_Width, h = heatMap.m_Height;
    if (w <= 0 || h <= 0 || side <= 0 || heatMap.m_Rgb.size() != size_t(3) * w * h)
        return region;
    // A summed-area table of the differences: sum[(y) * (w + 1) + x] over the pixels above
    // and to the left of (x, y).
    std::vector<double> sum(size_t(w + 1) * (h + 1), 0.0);
    bool any = false;
    for (int y = 0; y < h; y++) {
        double row = 0;
        for (int x = 0; x < w; x++) {
            const unsigned char *p = &heatMap.m_Rgb[3 * (size_t(y) * w + x)];
            const double d = differenceOfHeatColour({p[0], p[1], p[2]});
            any = any || d > 0;
            row += d;
            sum[size_t(y + 1) * (w + 1) + x + 1] = sum[size_t(y) * (w + 1) + x + 1] + row;
        }
    }
    if (!any)
        return region;
    const int sw = std::min(side, w), sh = std::min(side, h);
    const auto at = [&](int x, int y) { return sum[size_t(y) * (w + 1) + x]; };
    double best = -1;
    for (int y = 0; y + sh <= h; y++)
        for (int x = 0; x + sw <= w; x++) {
            const double s = at(x + sw, y + sh) - at(x, y + sh) - at(x + sw, y) + at(x, y);
            if (s > best) {
                best = s;
                region.m_X = x;
                region.m_Y = y;
            }
        }
    region.m_Width = sw;
    region.m_Height = sh;
    region.m_ImageWidth = w;
    region.m_ImageHeight = h;
    return region;
}
