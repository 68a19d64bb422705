#include "app/view/render_worker.h"

namespace rubble::app::view {

sim::Result<std::unique_ptr<RenderWorker>> RenderWorker::start(
    const render::RendererOptions& fonts) {
  std::unique_ptr<RenderWorker> w(new RenderWorker());
  std::promise<sim::Status> ready;
  std::future<sim::Status> started = ready.get_future();
  RenderWorker* self = w.get();
  w->thread_ = std::thread([self, fonts, &ready] { self->loop(fonts, ready); });
  sim::Status s = started.get();
  if (!s) return s.error();  // the thread has returned; the destructor joins it
  return w;
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void RenderWorker::loop(const render::RendererOptions& fonts, std::promise<sim::Status>& ready) {
  auto renderer = render::Renderer::create(fonts);
  if (!renderer) {
    ready.set_value(renderer.error());
    return;
  }
  ready.set_value(sim::okStatus());
  while (true) {
    std::packaged_task<sim::Status(render::Renderer&)> job;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // stopping, nothing left
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    job(**renderer);
  }
}

sim::Status RenderWorker::run(const std::function<sim::Status(render::Renderer&)>& job) {
  std::packaged_task<sim::Status(render::Renderer&)> task(job);
  std::future<sim::Status> done = task.get_future();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (stopping_) return sim::Error{"the viewer is shutting down"};
    jobs_.push_back(std::move(task));
  }
  wake_.notify_one();
  return done.get();
}

}  // namespace rubble::app::view
