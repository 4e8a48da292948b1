// A video's frames rendered on a thread of their own and handed over in order.
#include "render/frame_pipeline.h"

#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "render/frame_renderer.h"

namespace rfpt::render {
namespace {

// The hand-over between the render thread and the consumer. Frame f lives in
// slot f % n; rendering frame f may start once frame f - n has been consumed.
class Slots {
 public:
  Slots(int count, std::size_t bytes)
      : buffers_(count, std::vector<unsigned char>(bytes)),
        frame_(count, kFree),
        ready_(count, false) {}

  // Blocks until frame `f`'s slot is free and claims it; nullptr once aborted.
  unsigned char* Claim(std::size_t f) {
    std::unique_lock lock(mutex_);
    const int s = Slot(f);
    changed_.wait(lock, [&] { return aborted_ || frame_[s] == kFree; });
    if (aborted_) return nullptr;
    frame_[s] = static_cast<long>(f);
    return buffers_[s].data();
  }

  void Publish(std::size_t f) {
    const std::lock_guard lock(mutex_);
    ready_[Slot(f)] = true;
    changed_.notify_all();
  }

  // Blocks until frame `f` is rendered; nullptr once aborted.
  const unsigned char* Take(std::size_t f) {
    std::unique_lock lock(mutex_);
    const int s = Slot(f);
    changed_.wait(lock, [&] {
      return aborted_ || (frame_[s] == static_cast<long>(f) && ready_[s]);
    });
    return aborted_ ? nullptr : buffers_[s].data();
  }

  void Release(std::size_t f) {
    const std::lock_guard lock(mutex_);
    frame_[Slot(f)] = kFree;
    ready_[Slot(f)] = false;
    changed_.notify_all();
  }

  // Stops everyone; the first error is kept for the consumer to rethrow.
  void Abort(std::exception_ptr error) {
    const std::lock_guard lock(mutex_);
    if (error && !error_) error_ = error;
    aborted_ = true;
    changed_.notify_all();
  }

  std::exception_ptr error() {
    const std::lock_guard lock(mutex_);
    return error_;
  }

 private:
  static constexpr long kFree = -1;
  int Slot(std::size_t f) const {
    return static_cast<int>(f % buffers_.size());
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<std::vector<unsigned char>> buffers_;
  std::vector<long> frame_;
  std::vector<bool> ready_;
  bool aborted_ = false;
  std::exception_ptr error_;
};

constexpr int kBuffers = 3;  // frames in flight between render and encode

void Work(const PlantModel& plant, const std::vector<PanelTrack>& tracks,
          const PipelineSettings& settings, Slots& slots) {
  try {
    FrameRenderer renderer(plant, tracks, settings.width, settings.height,
                           settings.quality);
    const std::size_t frames = tracks.front().frames.size();
    for (std::size_t f = 0; f < frames; ++f) {
      unsigned char* bgra = slots.Claim(f);
      if (bgra == nullptr) return;
      renderer.Render(f, bgra);
      slots.Publish(f);
    }
  } catch (...) {
    slots.Abort(std::current_exception());
  }
}

// Stops and joins the render thread however the consumer leaves.
class RenderThread {
 public:
  RenderThread(const PlantModel& plant, const std::vector<PanelTrack>& tracks,
               const PipelineSettings& settings, Slots& slots)
      : slots_(slots),
        thread_(Work, std::cref(plant), std::cref(tracks), std::cref(settings),
                std::ref(slots)) {}
  ~RenderThread() {
    slots_.Abort(nullptr);
    thread_.join();
  }

 private:
  Slots& slots_;
  std::thread thread_;
};

}  // namespace

void RenderFramesInOrder(const PlantModel& plant,
                         const std::vector<PanelTrack>& tracks,
                         const PipelineSettings& settings,
                         const FrameSink& sink) {
  const std::size_t frames = tracks.front().frames.size();
  Slots slots(kBuffers, FrameBytes(settings.width, settings.height));
  {
    RenderThread thread(plant, tracks, settings, slots);
    try {
      for (std::size_t f = 0; f < frames; ++f) {
        const unsigned char* bgra = slots.Take(f);
        if (bgra == nullptr) break;  // the render thread failed: rethrown below
        sink(f, bgra);
        slots.Release(f);
      }
    } catch (...) {
      slots.Abort(std::current_exception());
    }
  }
  if (const std::exception_ptr error = slots.error())
    std::rethrow_exception(error);
}

}  // namespace rfpt::render
