#include "render/movie_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <cstdarg>
#include <cstdio>
#include <mutex>
#include <utility>

#include "render/av_error.h"
#include "render/png_io.h"
#include "render/yuv.h"
#include "sim/io/atomic_file.h"

namespace rubble::render {
namespace {

// libavcodec's libx264 wrapper only warns of an x264-params entry that x264_param_parse rejects
// ("Error parsing option 'key = value'.") and opens the encoder without it. To make that an
// error, the warnings logged on this thread while the encoder opens are collected by a log
// callback installed once, which also passes every message on to libavutil's own (that prints
// what the log level lets through, as before).
thread_local std::vector<std::string>* tWarnings = nullptr;

void collectWarnings(void* avcl, int level, const char* fmt, va_list args) {
  if (tWarnings && level <= AV_LOG_WARNING) {
    char line[1024];
    int prefix = 1;
    va_list copy;
    va_copy(copy, args);
    av_log_format_line2(avcl, level, fmt, copy, line, sizeof line, &prefix);
    va_end(copy);
    tWarnings->push_back(line);
  }
  av_log_default_callback(avcl, level, fmt, args);
}

// "key=value:key=value" as its entries; an entry without '=' or with an empty key is an error.
sim::Result<std::vector<std::pair<std::string, std::string>>> splitParams(
    const std::string& params) {
  std::vector<std::pair<std::string, std::string>> out;
  for (std::size_t start = 0; start < params.size();) {
    std::size_t end = params.find(':', start);
    if (end == std::string::npos) end = params.size();
    const std::string item = params.substr(start, end - start);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0)
      return sim::Error{"encoder settings '" + params + "': '" + item +
                        "' is not key=value (the form is key=value:key=value, e.g. "
                        "keyint=60:bframes=0)"};
    out.emplace_back(item.substr(0, eq), item.substr(eq + 1));
    start = end + 1;
  }
  return out;
}

}  // namespace

struct MovieWriter::Av {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  std::vector<AVFrame*> frames;  // every frame buffer (the queue's and the spares')
  AVPacket* packet = nullptr;
  SwsContext* sws = nullptr;
  bool fileOpen = false;
  ~Av() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    for (AVFrame*& f : frames) av_frame_free(&f);
    avcodec_free_context(&codec);
    if (format) {
      if (fileOpen) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

MovieWriter::~MovieWriter() {
  stopWorker();
  if (!finished_ && av_) {
    av_.reset();
    std::remove(tmpPath_.c_str());
  }
}

sim::Result<std::unique_ptr<MovieWriter>> MovieWriter::open(const std::string& path,
                                                            const MovieOptions& o) {
  if (o.width <= 0 || o.height <= 0 || o.width % 2 || o.height % 2)
    return sim::Error{"movie size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                      ": H.264 with 4:2:0 chroma needs positive, even sides"};
  if (sim::Status s = checkReplaceable(path); !s) return s.error();
  if (o.fps < 1 || o.fps > 240)
    return sim::Error{"movie fps " + std::to_string(o.fps) + " out of range [1, 240]"};
  av_log_set_level(AV_LOG_ERROR);  // x264's per-movie statistics are noise on a terminal
  const AVCodec* encoder = avcodec_find_encoder_by_name(o.encoder.c_str());
  if (!encoder)
    return sim::Error{"the H.264 encoder '" + o.encoder + "' is not in this libavcodec " +
                      "(Debian 12's libavcodec59 includes libx264); write a PNG sequence "
                      "instead with --frames-dir DIR"};
  std::unique_ptr<MovieWriter> w(new MovieWriter);
  w->path_ = path;
  w->tmpPath_ = sim::temporaryPathFor(path);
  w->options_ = o;
  w->av_ = std::make_unique<Av>();
  Av& av = *w->av_;
  int err = avformat_alloc_output_context2(&av.format, nullptr, "mp4", w->tmpPath_.c_str());
  if (err < 0 || !av.format) return sim::Error{"MP4 muxer unavailable: " + avError(err)};
  av.codec = avcodec_alloc_context3(encoder);
  av.codec->width = o.width;
  av.codec->height = o.height;
  av.codec->time_base = AVRational{1, o.fps};
  av.codec->framerate = AVRational{o.fps, 1};
  av.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  av.codec->gop_size = 2 * o.fps;  // a key frame every 2 s: seeking stays quick
  av.codec->color_primaries = AVCOL_PRI_BT709;
  av.codec->color_trc = AVCOL_TRC_BT709;
  av.codec->colorspace = AVCOL_SPC_BT709;
  av.codec->color_range = AVCOL_RANGE_MPEG;
  if (av.format->oformat->flags & AVFMT_GLOBALHEADER)
    av.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(av.codec->priv_data, "preset", o.preset.c_str(), 0);
  if (!o.tune.empty() && av_opt_set(av.codec->priv_data, "tune", o.tune.c_str(), 0) < 0)
    return sim::Error{"movie tune '" + o.tune + "': '" + o.encoder + "' takes no tune"};
  if (o.crf > 51 || o.qp > 51 || (o.crf < 0 && o.qp < 0))
    return sim::Error{"movie quality crf " + std::to_string(o.crf) + ", qp " +
                      std::to_string(o.qp) + ": give crf 0..51 or (crf < 0) qp 0..51"};
  if (o.crf >= 0)
    av_opt_set(av.codec->priv_data, "crf", std::to_string(o.crf).c_str(), 0);
  else
    av_opt_set(av.codec->priv_data, "qp", std::to_string(o.qp).c_str(), 0);
  if (o.threads < 0)
    return sim::Error{"movie encoder threads " + std::to_string(o.threads) + ": 0 (auto) or more"};
  av.codec->thread_count = o.threads;
  auto params = splitParams(o.params);
  if (!params) return params.error();
  if (!o.params.empty() &&
      av_opt_set(av.codec->priv_data, "x264-params", o.params.c_str(), 0) < 0)
    return sim::Error{"encoder settings '" + o.params + "': '" + o.encoder +
                      "' takes no x264-params"};
  static std::once_flag logHook;
  std::call_once(logHook, [] { av_log_set_callback(collectWarnings); });
  std::vector<std::string> warnings;
  tWarnings = &warnings;
  err = avcodec_open2(av.codec, encoder, nullptr);
  tWarnings = nullptr;
  for (const std::string& w : warnings)
    if (err < 0 && w.find("Error setting preset/tune") != std::string::npos)
      return sim::Error{"x264 has no preset '" + o.preset + "'" +
                        (o.tune.empty() ? "" : " or no tune '" + o.tune + "'") +
                        " (presets ultrafast superfast veryfast faster fast medium slow slower "
                        "veryslow placebo; tunes film animation grain stillimage psnr ssim "
                        "fastdecode zerolatency)"};
  if (err < 0)
    return sim::Error{"cannot open encoder '" + o.encoder + "' for " + std::to_string(o.width) +
                      "x" + std::to_string(o.height) + " at " + std::to_string(o.fps) +
                      " fps: " + avError(err)};
  for (const auto& [key, value] : *params)
    for (const std::string& w : warnings)
      if (w.find("Error parsing option '" + key + " = ") != std::string::npos)
        return sim::Error{"encoder settings '" + o.params + "': x264 has no setting '" + key +
                          "' or refuses its value '" + value + "' (x264 --fullhelp lists them)"};
  av.stream = avformat_new_stream(av.format, nullptr);
  av.stream->time_base = av.codec->time_base;
  avcodec_parameters_from_context(av.stream->codecpar, av.codec);
  if ((err = avio_open(&av.format->pb, w->tmpPath_.c_str(), AVIO_FLAG_WRITE)) < 0)
    return sim::Error{"cannot write '" + w->tmpPath_ + "': " + avError(err)};
  av.fileOpen = true;
  AVDictionary* muxOptions = nullptr;
  av_dict_set(&muxOptions, "movflags", "+faststart", 0);  // index first: plays while loading
  err = avformat_write_header(av.format, &muxOptions);
  av_dict_free(&muxOptions);
  if (err < 0) return sim::Error{"cannot start MP4 '" + w->tmpPath_ + "': " + avError(err)};
  for (std::size_t k = 0; k <= kQueueDepth; ++k) {
    AVFrame* f = av_frame_alloc();
    if (!f) return sim::Error{"cannot allocate a video frame"};
    av.frames.push_back(f);
    f->format = AV_PIX_FMT_YUV420P;
    f->width = o.width;
    f->height = o.height;
    if ((err = av_frame_get_buffer(f, 0)) < 0)
      return sim::Error{"cannot allocate a video frame: " + avError(err)};
    w->spare_.push_back(f);
  }
  av.packet = av_packet_alloc();
  if (o.swscale) {
    av.sws = sws_getContext(o.width, o.height, AV_PIX_FMT_RGBA, o.width, o.height,
                            AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (!av.sws) return sim::Error{"libswscale cannot convert RGBA to YUV 4:2:0"};
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(av.sws, bt709, 1, bt709, 0, 0, 1 << 16, 1 << 16);
  }
  w->worker_ = std::thread(&MovieWriter::work, w.get());
  return w;
}

void MovieWriter::work() {
  std::int64_t pts = 0;
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing, and nothing left
    AVFrame* frame = queue_.front();
    queue_.pop_front();
    const bool failed = !error_;
    lock.unlock();
    sim::Status s = failed ? sim::okStatus() : encode(frame, pts++);
    lock.lock();
    if (!s && error_) error_ = s;
    spare_.push_back(frame);
    changed_.notify_all();
  }
}

void MovieWriter::stopWorker() {
  if (!worker_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
  }
  changed_.notify_all();
  worker_.join();
}

sim::Status MovieWriter::addFrame(const Image& image) {
  if (finished_ || !worker_.joinable())
    return sim::Error{"movie '" + path_ + "' is already finished"};
  if (image.width != options_.width || image.height != options_.height)
    return sim::Error{"movie frame of " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " px, the movie is " +
                      std::to_string(options_.width) + "x" + std::to_string(options_.height)};
  AVFrame* frame = nullptr;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return !spare_.empty() || !error_; });
    if (!error_) return error_;
    frame = spare_.back();
    spare_.pop_back();
  }
  // A spare frame is the caller's alone: the encoder let go of it before the worker returned
  // it (libavcodec drops its reference once the frame is encoded; should it keep one, the
  // frame gets a buffer of its own here).
  if (int err = av_frame_make_writable(frame); err < 0) {
    std::lock_guard<std::mutex> lock(mutex_);
    spare_.push_back(frame);
    return sim::Error{"video frame not writable: " + avError(err)};
  }
  if (options_.swscale) {
    const std::uint8_t* src[1] = {image.rgba.data()};
    const int srcStride[1] = {image.stride()};
    sws_scale(av_->sws, src, srcStride, 0, image.height, frame->data, frame->linesize);
  } else {
    rgbaToYuv420(image, {frame->data[0], frame->data[1], frame->data[2], frame->linesize[0],
                         frame->linesize[1], frame->linesize[2]});
  }
  std::lock_guard<std::mutex> lock(mutex_);
  queue_.push_back(frame);
  ++frames_;
  changed_.notify_all();
  return sim::okStatus();
}

sim::Status MovieWriter::encode(AVFrame* frame, std::int64_t pts) {
  Av& av = *av_;
  frame->pts = pts;
  if (int err = avcodec_send_frame(av.codec, frame); err < 0)
    return sim::Error{"encoding frame " + std::to_string(pts) + " failed: " + avError(err)};
  return drain();
}

sim::Status MovieWriter::drain() {
  Av& av = *av_;
  while (true) {
    const int err = avcodec_receive_packet(av.codec, av.packet);
    if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) break;
    if (err < 0) return sim::Error{"encoder failed: " + avError(err)};
    // Every frame lasts one tick: without a duration the MP4 edit list ends at the last frame's
    // start and players drop that frame.
    av.packet->duration = 1;
    av_packet_rescale_ts(av.packet, av.codec->time_base, av.stream->time_base);
    av.packet->stream_index = av.stream->index;
    if (int werr = av_interleaved_write_frame(av.format, av.packet); werr < 0)
      return sim::Error{"cannot write to '" + tmpPath_ + "': " + avError(werr)};
  }
  return sim::okStatus();
}

sim::Status MovieWriter::finish() {
  if (finished_) return sim::okStatus();
  stopWorker();  // every queued frame encoded
  if (!error_) return error_;
  Av& av = *av_;
  if (int err = avcodec_send_frame(av.codec, nullptr); err < 0)
    return sim::Error{"cannot flush the encoder: " + avError(err)};
  if (sim::Status s = drain(); !s) return s;
  if (int err = av_write_trailer(av.format); err < 0)
    return sim::Error{"cannot finish MP4 '" + tmpPath_ + "': " + avError(err)};
  avio_closep(&av.format->pb);
  av.fileOpen = false;
  if (std::rename(tmpPath_.c_str(), path_.c_str()) != 0)
    return sim::Error{"cannot move '" + tmpPath_ + "' to '" + path_ + "'"};
  finished_ = true;
  return sim::okStatus();
}

}  // namespace rubble::render
