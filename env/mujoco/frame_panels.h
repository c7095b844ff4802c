// A rendered frame shown for people: its colour, depth and segmentation side by side (encode it with
// env/media/png_image.h).
#pragma once

#include <mujoco/mujoco.h>

#include "env/media/rgb_image.h"
#include "env/mujoco/offscreen_renderer.h"

namespace rummage {

// A frame's three layers side by side: colour; depth (white at the nearest hit, darkening linearly to near-black 1 m
// further and beyond, nothing hit dark blue); segmentation (one colour per body, background black).
RgbImage FramePanels(const Frame& frame, const mjModel* model);

}  // namespace rummage
