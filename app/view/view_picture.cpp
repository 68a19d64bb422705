#include "app/view/view_picture.h"

#include <algorithm>
#include <cstdio>

#include "sim/io/frame_select.h"
#include "sim/io/json.h"

namespace rubble::app::view {
namespace {

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", t);
  return text;
}

// The frame of `other` at the instant of `first`'s frame `index`: the recorded runs' own
// matching (sim/io/frame_select.h) when both are recorded, else the nearest time.
sim::Result<std::size_t> matchingFrame(const PanelSource& first, std::size_t index,
                                       const PanelSource& other, std::string& note) {
  const std::vector<FrameEntry> a = first.frames(), b = other.frames();
  if (b.empty()) return sim::Error{other.label() + " has no frame yet"};
  std::size_t best = 0;
  if (first.trajectory() && other.trajectory()) {
    auto picks = sim::matchFrames({first.trajectory(), other.trajectory()}, {index},
                                  {first.label(), other.label()});
    if (picks) return (*picks)[1][0];
    std::string unused;
    auto nearest = sim::nearestTimeFrame(*other.trajectory(), a[index].time, unused);
    if (!nearest) return nearest.error();
    best = *nearest;
  } else {
    for (std::size_t i = 1; i < b.size(); ++i)
      if (std::abs(b[i].time - a[index].time) < std::abs(b[best].time - a[index].time)) best = i;
  }
  if (std::abs(b[best].time - a[index].time) > 1e-6)
    note += other.label() + " has no frame at t = " + seconds(a[index].time) +
            " s: showing its nearest, quake " + std::to_string(b[best].quake) + " at t = " +
            seconds(b[best].time) + " s\n";
  return best;
}

}  // namespace

std::vector<sim::PileFrame> ComposedFrame::panels() const {
  std::vector<sim::PileFrame> p;
  for (std::size_t k = 0; k < frames.size(); ++k) p.push_back({&models[k], &frames[k]});
  return p;
}

std::vector<const PanelSource*> shownSources(const std::vector<const PanelSource*>& all,
                                             const FrameQuery& query) {
  if (query.runs.empty()) return all;
  std::vector<const PanelSource*> out;
  for (std::size_t r : query.runs) out.push_back(all.at(r));  // parseFrameQuery checked r
  return out;
}

render::View fittedView(const std::vector<const PanelSource*>& sources) {
  render::View v;
  v.halfWidth = 0.0;
  for (const PanelSource* s : sources) v.halfWidth = std::max(v.halfWidth, s->extent());
  v.halfWidth = v.halfWidth > 0.0 ? v.halfWidth * 1.04 : 25.0;  // fitView's margin
  return v;
}

std::size_t leadPosition(const FrameQuery& query) {
  if (!query.lead) return 0;
  if (query.runs.empty()) return *query.lead;
  // parseFrameQuery checked that the lead is one of the runs shown.
  return static_cast<std::size_t>(std::find(query.runs.begin(), query.runs.end(), *query.lead) -
                                  query.runs.begin());
}

sim::Result<ComposedFrame> composeFrame(const std::vector<const PanelSource*>& sources,
                                        const FrameQuery& query, const render::PictureLook& look) {
  if (sources.empty()) return sim::Error{"no run to show"};
  const std::size_t lead = leadPosition(query);
  if (lead >= sources.size()) return sim::Error{"parameter lead: not a run shown"};
  const std::size_t count = sources[lead]->frames().size();
  if (query.frame >= count)
    return sim::Error{"parameter frame=" + std::to_string(query.frame) + ": " +
                      sources[lead]->label() + " has frames 0.." +
                      std::to_string(count == 0 ? 0 : count - 1)};
  ComposedFrame out;
  std::vector<render::ValueInputs> inputs;
  std::vector<ShownFrame> shown;
  std::vector<sim::Snapshot> references;
  shown.reserve(sources.size());
  references.reserve(sources.size());
  for (std::size_t k = 0; k < sources.size(); ++k) {
    std::size_t index = query.frame;
    if (k != lead) {
      auto m = matchingFrame(*sources[lead], query.frame, *sources[k], out.note);
      if (!m) return m.error();
      index = *m;
    }
    auto f = sources[k]->frame(index);
    if (!f) return f.error();
    shown.push_back(std::move(*f));
    out.models.push_back(sources[k]->model());
    if (query.color == render::ColorBy::Displacement) {
      auto ref = sources[k]->periodEnd(query.since, out.note);
      if (!ref) return ref.error();
      references.push_back(std::move(*ref));
    }
  }
  if (query.color != render::ColorBy::Size) {
    for (std::size_t k = 0; k < shown.size(); ++k) {
      render::ValueInputs in;
      in.model = &out.models[k];
      in.now = &shown[k].now;
      in.before = shown[k].before ? &*shown[k].before : nullptr;
      in.speed = shown[k].speed.empty() ? nullptr : &shown[k].speed;
      in.spin = shown[k].spin.empty() ? nullptr : &shown[k].spin;
      if (!references.empty()) {
        in.reference = &references[k];
        in.referenceName = "quake " + std::to_string(references[k].quake);
      }
      inputs.push_back(in);
    }
    auto values = render::grainValues(query.color, inputs);
    if (!values) return values.error();
    out.style.values = std::move(*values);
  }
  if (query.chains)
    for (std::size_t k = 0; k < shown.size(); ++k)
      if (!shown[k].now.hasContacts)
        out.note += sources[k]->label() +
                    ": no force chains, this frame holds no contacts (record them with "
                    "--frames-contacts)\n";
  for (ShownFrame& f : shown) out.frames.push_back(std::move(f.now));
  render::FigureStyle& style = out.style;
  auto values = std::move(style.values);
  style = look.style;
  style.values = std::move(values);
  style.width = query.width;
  style.height = query.height;
  style.colorBar = query.colorBar;
  style.panel.marks = query.marks;
  style.panel.chains = query.chains;
  style.panel.overlays = query.overlays;
  style.view = query.view ? *query.view : fittedView(sources);
  if (!style.scale) {
    std::vector<const sim::PileModel*> models;
    for (const auto& m : out.models) models.push_back(&m);
    style.scale = render::radiusScale(look.colormap.kind(), models);
  }
  const int n = static_cast<int>(sources.size());
  if (n > 1 && style.columns == 0) style.columns = n;  // side by side, one row
  out.layout =
      render::layoutForImageSize(n, style.columns, style.width, style.height, style.colorBar);
  bool backendsDiffer = false;
  for (const auto& m : out.models) backendsDiffer |= m.backend != out.models[0].backend;
  for (std::size_t k = 0; k < sources.size(); ++k)
    out.labels.push_back(n > 1 ? render::panelLetter(static_cast<int>(k)) + " " +
                                     (backendsDiffer ? out.models[k].backend : sources[k]->label())
                               : std::string());
  return out;
}

std::string layoutJson(const ComposedFrame& frame) {
  sim::Json j;
  j["width"] = frame.layout.width;
  j["height"] = frame.layout.height;
  const render::View v = *frame.style.view;
  j["view"] = {{"cx", v.cx}, {"cy", v.cy}, {"hw", v.halfWidth}};
  j["panels"] = sim::Json::array();
  for (const render::Rect& r : frame.layout.panels) j["panels"].push_back({r.x, r.y, r.w, r.h});
  return j.dump();
}

}  // namespace rubble::app::view
