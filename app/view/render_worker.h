#pragma once
// The viewer's one OSMesa renderer on its own thread: a Renderer owns one GL context, which
// belongs to the thread that made it current, while the HTTP server answers on a pool of
// threads. Requests queue here and run one at a time; each caller waits for its own job.

#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "render/renderer.h"
#include "sim/result.h"

namespace rubble::app::view {

class RenderWorker {
 public:
  /// Starts the thread and creates the renderer on it; errors are the renderer's.
  static sim::Result<std::unique_ptr<RenderWorker>> start(const render::RendererOptions& fonts);
  /// Finishes the queued jobs and joins the thread.
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  /// Runs `job` on the render thread with its renderer and waits for it.
  sim::Status run(const std::function<sim::Status(render::Renderer&)>& job);

 private:
  RenderWorker() = default;
  void loop(const render::RendererOptions& fonts, std::promise<sim::Status>& ready);

  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<sim::Status(render::Renderer&)>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace rubble::app::view
