#include "app/view/view_server.h"

#include <httplib.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <list>
#include <map>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include "app/view/access_token.h"
#include "app/view/page_assets.h"
#include "app/view/render_worker.h"
#include "app/view/served_files.h"
#include "app/view/view_picture.h"
#include "app/view/view_query.h"
#include "render/figure.h"
#include "render/jpeg_io.h"
#include "render/pictures.h"
#include "render/png_io.h"
#include "sim/analysis/run_analysis.h"
#include "sim/io/json.h"

namespace rubble::app::view {
namespace {

namespace fs = std::filesystem;

// Frames are streamed, not archived: JPEG (libjpeg-turbo, 4:4:4) by default, 2-3x faster to
// encode than the fastest PNG; with fmt=png, zlib level 1 without row filters, the fastest PNG
// that still shrinks a flat-colour frame ~7x (docs/PERFORMANCE.md, Viewer).
const render::PngOptions kFramePng{1, false};
constexpr std::size_t kCacheEntries = 96;
constexpr int kMaxPictureSide = 8192;

// The last frames encoded, by everything that decides their bytes: scrubbing back and forth,
// several tabs on one run and a paused live world cost one render each.
class FrameCache {
 public:
  struct Entry {
    std::string bytes, layout, note;
    bool png = false;
  };
  std::shared_ptr<const Entry> find(const std::string& key) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = index_.find(key);
    if (it == index_.end()) return nullptr;
    order_.splice(order_.begin(), order_, it->second);
    return it->second->second;
  }
  void put(const std::string& key, std::shared_ptr<const Entry> e) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (auto it = index_.find(key); it != index_.end()) order_.erase(it->second);
    order_.emplace_front(key, std::move(e));
    index_[key] = order_.begin();
    while (order_.size() > kCacheEntries) {
      index_.erase(order_.back().first);
      order_.pop_back();
    }
  }

 private:
  std::mutex mutex_;
  std::list<std::pair<std::string, std::shared_ptr<const Entry>>> order_;
  std::unordered_map<std::string, decltype(order_)::iterator> index_;
};

std::string queryKey(const FrameQuery& q, const std::vector<const PanelSource*>& shown) {
  std::ostringstream k;
  k.precision(17);
  k << q.frame << '|' << (q.lead ? static_cast<long long>(*q.lead) : -1LL) << '|' << q.width << 'x' << q.height << '|' << render::colorByName(q.color) << '|'
    << q.since << '|' << q.colormap << '|' << q.marks << q.chains << q.overlays << q.colorBar
    << q.png;
  if (q.view) k << '|' << q.view->cx << ',' << q.view->cy << ',' << q.view->halfWidth;
  for (const PanelSource* s : shown) k << '|' << s << '@' << s->version();
  return k.str();
}

void sendError(httplib::Response& res, int status, const std::string& message) {
  res.status = status;
  res.set_content(sim::Json{{"error", message}}.dump() + "\n", "application/json");
}

void sendJson(httplib::Response& res, const sim::Json& j) {
  res.set_header("Cache-Control", "no-store");
  res.set_content(j.dump(), "application/json");
}

std::string safeName(std::string s) {
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '_') c = '_';
  return s.empty() ? "run" : s;
}

// A saved file's name starts with the runs it shows: "soft", "soft+box2d".
std::string namesOf(const std::vector<const PanelSource*>& shown) {
  std::string out;
  for (const PanelSource* s : shown) out += (out.empty() ? "" : "+") + safeName(s->label());
  return out;
}

}  // namespace

bool isLoopback(const std::string& host) {
  return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0;
}

struct ViewServer::Impl {
  ViewConfig config;
  std::vector<std::shared_ptr<PanelSource>> owned;
  std::vector<const PanelSource*> sources;
  LiveControl* live = nullptr;
  render::PictureLook look;
  std::map<std::string, render::Colormap> colormaps;
  std::vector<std::string> colormapNames;
  std::unique_ptr<RenderWorker> worker;
  httplib::Server http;
  FrameCache cache;
  std::atomic<std::uint64_t> rendered{0};
  std::mutex outMutex;  // names of saved files
  int port = 0;

  QueryLimits limits(int maxSide) const { return {sources.size(), colormapNames, maxSide}; }

  bool authorised(const httplib::Request& req) const {
    if (req.has_param("token")) return tokenMatches(req.get_param_value("token"), config.token);
    // An empty header is no claim (a page reloaded after it dropped the token from the address
    // bar has only its cookie).
    if (const std::string h = req.get_header_value("X-Rubble-Token"); !h.empty())
      return tokenMatches(h, config.token);
    const std::string cookie = req.get_header_value("Cookie");
    const std::string name = cookieName() + "=";
    for (std::size_t at = cookie.find(name); at != std::string::npos;
         at = cookie.find(name, at + 1)) {
      if (at > 0 && cookie[at - 1] != ' ' && cookie[at - 1] != ';') continue;
      const std::size_t start = at + name.size();
      const std::size_t end = std::min(cookie.find(';', start), cookie.size());
      if (tokenMatches(cookie.substr(start, end - start), config.token)) return true;
    }
    return false;
  }
  // One cookie per port: two viewers on one machine do not overwrite each other's.
  std::string cookieName() const { return "rubble_token_" + std::to_string(port); }

  render::PictureLook lookFor(const FrameQuery& q) const {
    render::PictureLook l = look;
    l.colormap = colormaps.at(q.colormap);
    return l;
  }

  sim::Result<std::shared_ptr<const FrameCache::Entry>> frame(const FrameQuery& q) {
    const std::vector<const PanelSource*> shown = shownSources(sources, q);
    const std::string key = queryKey(q, shown);
    if (auto hit = cache.find(key)) return hit;
    auto composed = composeFrame(shown, q, lookFor(q));
    if (!composed) return composed.error();
    auto entry = std::make_shared<FrameCache::Entry>();
    const render::PictureLook l = lookFor(q);
    sim::Status s = worker->run([&](render::Renderer& r) -> sim::Status {
      if (sim::Status st = render::renderFigure(r, composed->panels(), composed->labels, l.colormap,
                                                composed->style);
          !st)
        return st;
      auto bytes = q.png ? render::encodePng(r.image(), kFramePng) : render::encodeJpeg(r.image());
      if (!bytes) return bytes.error();
      entry->bytes = std::move(*bytes);
      entry->png = q.png;
      return sim::okStatus();
    });
    if (!s) return s.error();
    entry->layout = layoutJson(*composed);
    entry->note = composed->note;
    ++rendered;
    cache.put(key, entry);
    return std::shared_ptr<const FrameCache::Entry>(entry);
  }

  // A new file name in the output directory: BASE.EXT, else BASE-2.EXT, ….
  sim::Result<std::string> outputPath(const std::string& base, const std::string& ext) {
    std::lock_guard<std::mutex> lock(outMutex);
    std::error_code ec;
    fs::create_directories(config.outDir, ec);
    if (ec) return sim::Error{"cannot create '" + config.outDir + "': " + ec.message()};
    for (int k = 1; k < 100000; ++k) {
      const std::string name = base + (k > 1 ? "-" + std::to_string(k) : "") + ext;
      const std::string path = config.outDir + "/" + name;
      if (!fs::exists(fs::symlink_status(path, ec))) {
        std::ofstream(path, std::ios::binary).close();  // reserves the name
        return name;
      }
    }
    return sim::Error{"too many files named " + base + " in " + config.outDir};
  }

  sim::Json info() const {
    sim::Json j;
    j["runs"] = sim::Json::array();
    for (const PanelSource* s : sources) {
      const sim::PileModel m = s->model();
      std::size_t large = 0;
      for (auto l : m.large) large += l;
      sim::Json frames = sim::Json::array();
      for (const FrameEntry& f : s->frames())
        frames.push_back({f.quake, f.time, f.periodEnd ? 1 : 0, f.bigPsi});
      j["runs"].push_back({{"label", s->label()},
                           {"scene", m.scene},
                           {"backend", m.backend},
                           {"grains", m.size()},
                           {"large", large},
                           {"period", m.quakePeriod},
                           {"files", !s->dir().empty()},
                           {"version", s->version()},
                           {"frames", frames}});
    }
    bool growing = false;
    for (const PanelSource* s : sources) growing |= s->growing();
    j["growing"] = growing;
    j["colormaps"] = colormapNames;
    j["modes"] = {"size", "speed", "spin", "displacement", "population"};
    const render::View v = fittedView(sources);
    j["view"] = {{"cx", v.cx}, {"cy", v.cy}, {"hw", v.halfWidth}};
    j["live"] = live != nullptr ? sim::Json::parse(live->stateJson()) : sim::Json();
    return j;
  }

  sim::Json series() const {
    sim::Json j;
    j["runs"] = sim::Json::array();
    for (const PanelSource* s : sources) {
      const std::vector<sim::SeriesRow> rows = s->series();
      sim::Json points = sim::Json::array();
      for (const sim::SeriesRow& r : rows) points.push_back({r.quake, sim::finiteOrNull(r.bigPsi)});
      sim::Json fit = {{"ok", false}};
      if (rows.size() >= 3) {
        const sim::RunAnalysis a = sim::analyzeSeries(rows);
        const sim::ExponentialFit& f = sim::shownFit(a);
        fit = {{"ok", f.ok()},
               {"status", f.status},
               {"withOffset", f.withOffset},
               {"psiInf", sim::finiteOrNull(f.psiInf)},
               {"tau", sim::finiteOrNull(f.tau)},
               {"psi0", sim::finiteOrNull(f.psi0)}};
        if (f.ok()) {
          sim::Json curve = sim::Json::array();
          const double last = static_cast<double>(rows.back().quake);
          for (int k = 0; k <= 100; ++k) {
            const double n = last * k / 100.0;
            curve.push_back({n, f.at(n)});
          }
          fit["curve"] = curve;
        }
      }
      j["runs"].push_back({{"label", s->label()}, {"rows", points}, {"fit", fit}});
    }
    return j;
  }

  void routes() {
    http.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
      if (!authorised(req)) {
        res.status = 403;
        res.set_content(
            "403: this viewer needs its access token; open the URL that rubble view printed\n",
            "text/plain");
        return httplib::Server::HandlerResponse::Handled;
      }
      if (req.has_param("token"))  // later requests (images, downloads) carry the cookie
        res.set_header("Set-Cookie",
                       cookieName() + "=" + config.token + "; Path=/; HttpOnly; SameSite=Strict");
      res.set_header("X-Content-Type-Options", "nosniff");
      return httplib::Server::HandlerResponse::Unhandled;
    });
    http.set_exception_handler(
        [](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
          std::string what = "internal error";
          try {
            std::rethrow_exception(ep);
          } catch (const std::exception& e) {
            what = e.what();
          } catch (...) {
          }
          sendError(res, 500, what);
        });
    for (const PageAsset& a : pageAssets()) {
      const std::string path = a.path;
      auto handler = [&a](const httplib::Request&, httplib::Response& res) {
        res.set_header("Cache-Control", "no-cache");
        res.set_content(a.data, a.size, a.mime);
      };
      http.Get(path, handler);
      if (path == "/index.html") http.Get("/", handler);
    }
    // Browsers ask for an icon on their own; none is no error.
    http.Get("/favicon.ico",
             [](const httplib::Request&, httplib::Response& res) { res.status = 204; });
    http.Get("/api/info", [this](const httplib::Request& req, httplib::Response& res) {
      if (!onlyToken(req, res)) return;
      sendJson(res, info());
    });
    http.Get("/api/series", [this](const httplib::Request& req, httplib::Response& res) {
      if (!onlyToken(req, res)) return;
      sendJson(res, series());
    });
    http.Get("/api/frame", [this](const httplib::Request& req, httplib::Response& res) {
      auto q = parseFrameQuery(req.params, limits(4096));
      if (!q) return sendError(res, 400, q.error().message);
      auto f = frame(*q);
      if (!f) return sendError(res, 400, f.error().message);
      res.set_header("Cache-Control", "no-store");
      res.set_header("X-Rubble-Layout", (*f)->layout);
      if (!(*f)->note.empty()) res.set_header("X-Rubble-Note", oneLine((*f)->note));
      res.set_content((*f)->bytes, (*f)->png ? "image/png" : "image/jpeg");
    });
    http.Get("/api/grains", [this](const httplib::Request& req, httplib::Response& res) {
      auto q = parseFrameQuery(req.params, limits(4096));
      if (!q) return sendError(res, 400, q.error().message);
      grains(*q, res);
    });
    http.Post("/api/picture", [this](const httplib::Request& req, httplib::Response& res) {
      auto q = parseFrameQuery(req.params, limits(kMaxPictureSide));
      if (!q) return sendError(res, 400, q.error().message);
      picture(*q, res);
    });
    http.Post("/api/movie", [this](const httplib::Request& req, httplib::Response& res) {
      auto q = parseMovieQuery(req.params, limits(4096));
      if (!q) return sendError(res, 400, q.error().message);
      movie(*q, res);
    });
    http.Get(R"(/download/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
      auto path = resolveServedFile(config.outDir, req.matches[1]);
      if (!path) return sendError(res, 404, path.error().message);
      sendFile(*path, res, true);
    });
    http.Get(R"(/runs/(\d+)/(.+))", [this](const httplib::Request& req, httplib::Response& res) {
      const std::string index = req.matches[1];
      if (index.size() > 6 || std::stoul(index) >= sources.size())
        return sendError(
            res, 404, "no run " + index + " (runs 0.." + std::to_string(sources.size() - 1) + ")");
      const std::string dir = sources[std::stoul(index)]->dir();
      if (dir.empty()) return sendError(res, 404, "run " + index + " has no directory");
      auto path = resolveServedFile(dir, req.matches[2]);
      if (!path) return sendError(res, 404, path.error().message);
      sendFile(*path, res, false);
    });
    http.Get("/api/live", [this](const httplib::Request&, httplib::Response& res) {
      if (!live) return sendError(res, 404, "not a live view");
      res.set_content(live->stateJson(), "application/json");
    });
    http.Post(R"(/api/live/(run|pause|step|checkpoint|set))", [this](const httplib::Request& req,
                                                                     httplib::Response& res) {
      if (!live) {
        bool growing = false;
        for (const PanelSource* src : sources) growing |= src->growing();
        return sendError(res, 409,
                         growing ? "this view does not steer its world (the shell does)"
                                 : "this view shows recorded runs: there is no world to steer");
      }
      std::string arg;
      if (req.matches[1] == "set") {
        // Key and value apart: a second '=' inside one query value is not portable.
        auto key = single(req.params, "key");
        auto value = single(req.params, "value");
        if (!key || !value || !*key || !*value)
          return sendError(res, 400, "set needs key and value, e.g. key=contact.mu&value=0.5");
        arg = **key + "=" + **value;
      }
      if (sim::Status s = live->command(req.matches[1], arg); !s)
        return sendError(res, 400, s.error().message);
      res.set_content(live->stateJson(), "application/json");
    });
    http.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
      if (res.status == 404 && res.body.empty())
        sendError(res, 404, "no such page: " + req.path);
      else if (res.body.empty())
        sendError(res, res.status, "bad request");
    });
  }

  static std::string oneLine(std::string s) {
    while (!s.empty() && s.back() == '\n') s.pop_back();
    for (char& c : s)
      if (c == '\n' || c == '\r') c = ';';
    return s;
  }

  bool onlyToken(const httplib::Request& req, httplib::Response& res) {
    for (const auto& [name, value] : req.params)
      if (name != "token") {
        sendError(res, 400, "unknown parameter '" + name + "' (this route takes none)");
        return false;
      }
    return true;
  }

  void sendFile(const std::string& path, httplib::Response& res, bool attachment) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (!in) return sendError(res, 500, "cannot read " + fs::path(path).filename().string());
    const std::string name = fs::path(path).filename().string();
    const std::string ext = fs::path(path).extension().string();
    const char* mime = ext == ".png"    ? "image/png"
                       : ext == ".mp4"  ? "video/mp4"
                       : ext == ".json" ? "application/json"
                       : ext == ".csv" || ext == ".toml" || ext == ".txt" || ext == ".md"
                           ? "text/plain; charset=utf-8"
                           : "application/octet-stream";
    if (attachment) res.set_header("Content-Disposition", "attachment; filename=\"" + name + "\"");
    res.set_content(bytes.str(), mime);
  }

  void grains(const FrameQuery& q, httplib::Response& res) {
    auto composed = composeFrame(shownSources(sources, q), q, lookFor(q));
    if (!composed) return sendError(res, 400, composed.error().message);
    sim::Json panels = sim::Json::array();
    for (std::size_t k = 0; k < composed->frames.size(); ++k) {
      const render::PanelMapping map{composed->layout.panels[k], *composed->style.view};
      const sim::Snapshot& s = composed->frames[k];
      const sim::PileModel& m = composed->models[k];
      sim::Json g = sim::Json::array();
      for (std::size_t i = 0; i < s.size(); ++i)
        g.push_back({map.px(s.x[i]), map.py(s.y[i]), m.radius[i] * map.scale(), m.large[i]});
      panels.push_back({{"quake", s.quake}, {"time", s.time}, {"grains", g}});
    }
    sim::Json j = sim::Json::parse(layoutJson(*composed));
    j["frames"] = panels;
    sendJson(res, j);
  }

  void picture(const FrameQuery& q, httplib::Response& res) {
    auto composed = composeFrame(shownSources(sources, q), q, lookFor(q));
    if (!composed) return sendError(res, 400, composed.error().message);
    const std::string base = namesOf(shownSources(sources, q)) + "_quake" +
                             std::to_string(composed->frames[leadPosition(q)].quake) + "_" +
                             render::colorByName(q.color) + "_" + std::to_string(q.width) + "x" +
                             std::to_string(q.height);
    auto name = outputPath(base, ".png");
    if (!name) return sendError(res, 500, name.error().message);
    const std::string path = config.outDir + "/" + *name;
    const render::PictureLook l = lookFor(q);
    sim::Status s = worker->run([&](render::Renderer& r) -> sim::Status {
      if (sim::Status st = render::renderFigure(r, composed->panels(), composed->labels, l.colormap,
                                                composed->style);
          !st)
        return st;
      return render::writePng(path, r.image(), look.png);
    });
    if (!s) return sendError(res, 500, s.error().message);
    sendJson(res, {{"file", *name}, {"url", "/download/" + *name}, {"path", path}});
  }

  void movie(const MovieQuery& m, httplib::Response& res) {
    const std::vector<const PanelSource*> shown = shownSources(sources, m.look);
    const std::vector<FrameEntry> entries = shown[leadPosition(m.look)]->frames();
    std::vector<std::size_t> picks;
    for (std::size_t i = 0, k = 0; i < entries.size(); ++i)
      if (entries[i].quake >= m.from && entries[i].quake <= m.to && k++ % m.every == 0)
        picks.push_back(i);
    if (picks.empty())
      return sendError(
          res, 400,
          "no frame between quakes " + std::to_string(m.from) + " and " + std::to_string(m.to));
    if (m.look.width % 2 || m.look.height % 2)
      return sendError(res, 400, "a movie needs an even width and height (H.264 4:2:0)");
    const std::string base = namesOf(shown) + "_quakes" + std::to_string(m.from) +
                             "-" + std::to_string(m.to) + "_" + render::colorByName(m.look.color);
    auto name = outputPath(base, ".mp4");
    if (!name) return sendError(res, 500, name.error().message);
    const std::string path = config.outDir + "/" + *name;
    render::MovieOptions options;
    options.width = m.look.width;
    options.height = m.look.height;
    options.fps = m.fps.value_or(render::heldFrameRate(picks.size()));
    auto writer = render::MovieWriter::open(path, options);
    if (!writer) return sendError(res, 500, writer.error().message);
    FrameQuery q = m.look;
    if (!q.view) q.view = fittedView(shown);  // one window for the whole movie: no jitter
    const render::PictureLook l = lookFor(q);
    for (std::size_t i : picks) {
      q.frame = i;
      auto composed = composeFrame(shown, q, l);
      if (!composed) return sendError(res, 400, composed.error().message);
      sim::Status s = worker->run([&](render::Renderer& r) -> sim::Status {
        if (sim::Status st = render::renderFigure(r, composed->panels(), composed->labels,
                                                  l.colormap, composed->style);
            !st)
          return st;
        return (*writer)->addFrame(r.image());
      });
      if (!s) return sendError(res, 500, s.error().message);
    }
    if (sim::Status s = (*writer)->finish(); !s) return sendError(res, 500, s.error().message);
    sendJson(res, {{"file", *name},
                   {"url", "/download/" + *name},
                   {"path", path},
                   {"frames", picks.size()},
                   {"fps", options.fps}});
  }
};

ViewServer::ViewServer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

ViewServer::~ViewServer() { stop(); }

sim::Result<std::unique_ptr<ViewServer>> ViewServer::create(
    const ViewConfig& config, std::vector<std::shared_ptr<PanelSource>> sources,
    LiveControl* live) {
  if (sources.empty()) return sim::Error{"nothing to view: give a run directory or a scene"};
  auto impl = std::make_unique<Impl>();
  impl->config = config;
  if (impl->config.token.empty()) impl->config.token = newAccessToken();
  impl->owned = std::move(sources);
  for (const auto& s : impl->owned) impl->sources.push_back(s.get());
  impl->live = live;
  auto look = render::defaultLook();
  if (!look) return look.error();
  impl->look = *look;
  for (const std::string& name : render::Colormap::available(render::assetDir())) {
    auto map = render::Colormap::load(name, render::assetDir());
    if (!map) return map.error();
    impl->colormaps.emplace(name, *map);
    impl->colormapNames.push_back(name);
  }
  if (!impl->colormaps.count(render::kDefaultColormap))
    return sim::Error{"the default colormap is missing from " + render::assetDir()};
  auto worker = RenderWorker::start(impl->look.fonts);
  if (!worker) return worker.error();
  impl->worker = std::move(*worker);
  impl->http.new_task_queue = [n = config.threads] { return new httplib::ThreadPool(n); };
  impl->http.set_keep_alive_max_count(1000);  // a page fetches frame after frame on one socket
  impl->http.set_keep_alive_timeout(2);       // but an idle one frees its thread soon
  if (config.port == 0) {
    impl->port = impl->http.bind_to_any_port(config.host);
    if (impl->port < 0) return sim::Error{"cannot listen on " + config.host};
  } else {
    if (!impl->http.bind_to_port(config.host, config.port))
      return sim::Error{"cannot listen on " + config.host + ":" + std::to_string(config.port) +
                        " (in use? try --port 0 for any free port)"};
    impl->port = config.port;
  }
  impl->routes();
  return std::unique_ptr<ViewServer>(new ViewServer(std::move(impl)));
}

int ViewServer::port() const { return impl_->port; }
const std::string& ViewServer::token() const { return impl_->config.token; }

std::string ViewServer::url() const {
  const std::string& h = impl_->config.host;
  const std::string host = h.find(':') != std::string::npos ? "[" + h + "]" : h;
  return "http://" + host + ":" + std::to_string(port()) + "/?token=" + token();
}

void ViewServer::serve() { impl_->http.listen_after_bind(); }

void ViewServer::start() {
  thread_ = std::thread([this] { serve(); });
  while (!impl_->http.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void ViewServer::stop() {
  impl_->http.stop();
  if (thread_.joinable()) thread_.join();
}

std::uint64_t ViewServer::framesRendered() const { return impl_->rendered.load(); }

}  // namespace rubble::app::view
