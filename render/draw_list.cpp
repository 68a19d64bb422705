#include "render/draw_list.h"

namespace rubble::render {

void DrawList::addRect(float x0, float y0, float x1, float y1, Color color) {
  const float mid = 0.5f * (y0 + y1);
  lines.push_back({x0, mid, x1, mid, 0.5f * (y1 - y0), color});
}

}  // namespace rubble::render
