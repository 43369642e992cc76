// Where a difference heat map (compareImages) shows the most difference: the region the
// report shows enlarged beside the three images of a scene.
#pragma once

#include "ImageDiff.h"

struct ZoomRegion
{
    int m_X = 0; // top-left corner, in pixels of the image
    int m_Y = 0;
    int m_Width = 0; // 0: no region (the heat map shows no difference)
    int m_Height = 0;
    int m_ImageWidth = 0;
    int m_ImageHeight = 0;
    bool valid() const { return m_Width > 0 && m_Height > 0 && m_ImageWidth > 0 && m_ImageHeight > 0; }
};

// The difference a heat map's colour stands for (the inverse of heatMapColour, to the
// nearest of 1024 steps); 0 for black and for kForgivenColour.
double differenceOfHeatColour(Rgb8 colour);

// The square of side `side` (smaller where the image is) whose pixels' differences add up
// to the most, the first in scan order among equals; invalid when no pixel differs.
ZoomRegion worstRegion(const RgbImage &heatMap, int side);

// The side of the square worstRegion looks at for an image of width x height: an eighth
// of the shorter side, at least 16 pixels.
int zoomSide(int width, int height);
