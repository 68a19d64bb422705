#include "render/movie_reader.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <filesystem>

#include "render/av_error.h"

namespace rubble::render {
namespace {

struct Decoder {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* sws = nullptr;
  ~Decoder() {
    sws_freeContext(sws);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

}  // namespace

sim::Result<MovieInfo> readMovie(const std::string& path, const MovieFrameSink& sink) {
  Decoder d;
  if (int err = avformat_open_input(&d.format, path.c_str(), nullptr, nullptr); err < 0)
    return sim::Error{"cannot open movie '" + path + "': " + avError(err)};
  if (int err = avformat_find_stream_info(d.format, nullptr); err < 0)
    return sim::Error{"cannot read the streams of '" + path + "': " + avError(err)};
  const int index = av_find_best_stream(d.format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) return sim::Error{"'" + path + "' holds no video stream"};
  const AVStream* stream = d.format->streams[index];
  const AVCodec* codec = avcodec_find_decoder(stream->codecpar->codec_id);
  if (!codec) return sim::Error{"no decoder for the video of '" + path + "'"};
  d.codec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(d.codec, stream->codecpar);
  if (int err = avcodec_open2(d.codec, codec, nullptr); err < 0)
    return sim::Error{"cannot open the decoder of '" + path + "': " + avError(err)};
  MovieInfo info;
  info.width = stream->codecpar->width;
  info.height = stream->codecpar->height;
  info.fps = av_q2d(stream->avg_frame_rate);
  std::error_code ec;
  info.bytes = static_cast<std::int64_t>(std::filesystem::file_size(path, ec));
  d.packet = av_packet_alloc();
  d.frame = av_frame_alloc();
  Image image;
  image.resize(info.width, info.height);
  bool more = true;
  std::string error;
  auto receive = [&] {
    while (more && avcodec_receive_frame(d.codec, d.frame) == 0) {
      d.sws = sws_getCachedContext(d.sws, d.frame->width, d.frame->height,
                                   static_cast<AVPixelFormat>(d.frame->format), info.width,
                                   info.height, AV_PIX_FMT_RGBA, SWS_POINT, nullptr, nullptr,
                                   nullptr);
      if (!d.sws) {
        error = "libswscale cannot convert the frames of '" + path + "' to RGBA";
        more = false;
        return;
      }
      const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
      sws_setColorspaceDetails(d.sws, bt709, 0, bt709, 1, 0, 1 << 16, 1 << 16);
      std::uint8_t* dst[1] = {image.rgba.data()};
      const int stride[1] = {image.stride()};
      sws_scale(d.sws, d.frame->data, d.frame->linesize, 0, d.frame->height, dst, stride);
      more = sink(info.frames++, image);
    }
  };
  while (more && av_read_frame(d.format, d.packet) >= 0) {
    if (d.packet->stream_index == index) {
      while (more && avcodec_send_packet(d.codec, d.packet) == AVERROR(EAGAIN)) receive();
      receive();
    }
    av_packet_unref(d.packet);
  }
  if (more) {
    avcodec_send_packet(d.codec, nullptr);
    receive();
  }
  if (!error.empty()) return sim::Error{error};
  return info;
}

}  // namespace rubble::render
