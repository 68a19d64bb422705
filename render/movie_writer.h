#pragma once
// H.264 MP4 movies through libavcodec/libavformat (Debian 12: ffmpeg 5.1, encoder libx264).
// Frames are RGBA images, converted to YUV 4:2:0 (BT.709, limited range) by render/yuv.h (or
// libswscale, kept for comparison) on the caller's thread, straight from the caller's image.
// The file is written beside the target and renamed into place by finish(): a failed or
// interrupted movie never leaves a half-written file under the requested name. Encoding runs on
// a worker thread fed through a short queue of converted frames, so the caller renders frame
// k + 1 while frame k is encoded (the same frames in the same order: the same file).

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "render/image.h"
#include "sim/result.h"

struct AVFrame;  // libavutil

namespace rubble::render {

/// Encoder settings.
struct MovieOptions {
  int width = 1920;                 ///< frame width [px], even; 1920 for 1080p
  int height = 1080;                ///< frame height [px], even
  int fps = 30;                     ///< frames per second, 1..240
  /// Rate control: x264's constant rate factor `crf` (0 lossless .. 51) when crf >= 0, else the
  /// constant quantiser `qp` (0 lossless .. 51; I frames about 3 lower, x264's ipratio 1.4).
  /// Default qp 22: at 1080p ultrafast the same bytes a frame as CRF 20, as close or closer to
  /// the rendered frames in every frame (PSNR, SSIM), and 2.4 ms less CPU a frame: CRF needs
  /// x264's half-size look-ahead analysis of every frame (docs/PERFORMANCE.md, "Movies").
  int crf = -1;
  int qp = 22;
  /// x264 speed preset (ultrafast … veryslow). ultrafast: the fastest, and the closest to the
  /// rendered frames at a given quantiser (no psychovisual tuning), in files 2.6× veryfast's
  /// (docs/PERFORMANCE.md, "Movies").
  std::string preset = "ultrafast";
  /// x264 tune (film, animation, grain, stillimage, psnr, ssim, fastdecode, zerolatency, or
  /// several joined by ','); empty: none.
  std::string tune;
  std::string encoder = "libx264";  ///< libavcodec encoder name
  int threads = 0;                  ///< encoder threads (0: the encoder's choice)
  /// Extra libx264 settings "key=value:…" (`rubble movie --x264-params`, bench/movie_speed).
  /// An entry x264 does not take (unknown key, bad value) or one that is not key=value is an
  /// error of open() naming it; libavcodec 5.1 alone would only warn and go on without it.
  std::string params;
  bool swscale = false;             ///< convert with libswscale instead of render/yuv.h
};

class MovieWriter {
 public:
  /// Opens the encoder and the MP4 muxer. Errors: encoder missing (names it and the
  /// alternative, a PNG sequence), odd frame size, a bad x264 setting (names it), unwritable
  /// path. Nothing is written before the encoder is open.
  static sim::Result<std::unique_ptr<MovieWriter>> open(const std::string& path,
                                                        const MovieOptions& options);
  /// Abandons an unfinished movie (its temporary file is removed).
  ~MovieWriter();
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  /// Converts one frame to YUV and queues it for encoding (waits while the queue is full); it
  /// must have the movie's size. Returns the first encoding error of an earlier frame, if any.
  sim::Status addFrame(const Image& frame);
  /// Drains the encoder, writes the trailer and renames the file into place.
  sim::Status finish();
  /// Frames added so far.
  std::int64_t frames() const { return frames_; }

 private:
  MovieWriter() = default;
  sim::Status encode(AVFrame* frame, std::int64_t pts);
  sim::Status drain();
  void work();
  void stopWorker();
  struct Av;
  std::unique_ptr<Av> av_;
  std::string path_, tmpPath_;
  MovieOptions options_;
  std::int64_t frames_ = 0;
  bool finished_ = false;
  // The encoder thread and its queue; every codec and muxer call after open() happens on it (or
  // after it is joined), so those are never entered from two threads. The caller's thread only
  // fills spare frames (plain memory; libswscale's context is the caller's alone).
  static constexpr std::size_t kQueueDepth = 3;
  std::thread worker_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<AVFrame*> queue_;   // converted frames waiting for the encoder
  std::vector<AVFrame*> spare_;  // frames to fill (kQueueDepth + 1 in all)
  bool closing_ = false;
  sim::Status error_ = sim::okStatus();  // the first encoding error
};

}  // namespace rubble::render
