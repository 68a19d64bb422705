#include "render/draw_list.h"

namespace rubble::render {

void DrawList::addRect(float x0, float y0, float x1, float y1, Color color) {
  const float mid = 0.5f * (y0 + y1);
  LineItem rect;
  rect.x0 = x0;
  rect.x1 = x1;
  rect.y0 = rect.y1 = mid;
  rect.halfWidth = 0.5f * (y1 - y0);
  rect.color = color;
  lines.push_back(rect);
}

}  // namespace rubble::render
