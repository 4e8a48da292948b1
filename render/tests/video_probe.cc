// Test oracle: what an MP4 file holds, read back with libavformat.
#include "render/tests/video_probe.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/pixdesc.h>
}

#include <fstream>
#include <stdexcept>

namespace rfpt::render::testing {
namespace {

[[noreturn]] void Fail(const std::filesystem::path& file,
                       const std::string& what) {
  throw std::runtime_error(file.string() + ": " + what);
}

// The order of the top-level MP4 boxes: faststart moves "moov" in front of
// "mdat".
bool MoovBeforeMdat(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  for (;;) {
    unsigned char header[8];
    if (!in.read(reinterpret_cast<char*>(header), 8)) return false;
    const std::uint64_t size = (std::uint64_t{header[0]} << 24) |
                               (header[1] << 16) | (header[2] << 8) | header[3];
    const std::string type(reinterpret_cast<char*>(header) + 4, 4);
    if (type == "moov") return true;
    if (type == "mdat" || size < 8) return false;
    in.seekg(static_cast<std::streamoff>(size - 8), std::ios::cur);
  }
}

}  // namespace

VideoProbe ProbeVideo(const std::filesystem::path& file, long luma_frame) {
  VideoProbe p;
  AVFormatContext* format = nullptr;
  if (avformat_open_input(&format, file.c_str(), nullptr, nullptr) < 0)
    Fail(file, "cannot open");
  if (avformat_find_stream_info(format, nullptr) < 0) {
    avformat_close_input(&format);
    Fail(file, "no stream info");
  }
  const int index =
      av_find_best_stream(format, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (index < 0) {
    avformat_close_input(&format);
    Fail(file, "no video stream");
  }
  const AVStream* stream = format->streams[index];
  const AVCodecParameters* par = stream->codecpar;
  p.codec = avcodec_get_name(par->codec_id);
  const char* pix =
      av_get_pix_fmt_name(static_cast<AVPixelFormat>(par->format));
  p.pix_fmt = pix ? pix : "";
  p.width = par->width;
  p.height = par->height;
  p.stream_frames = static_cast<long>(stream->nb_frames);
  p.duration = format->duration > 0
                   ? static_cast<double>(format->duration) / AV_TIME_BASE
                   : 0;
  p.fps = av_q2d(stream->avg_frame_rate);

  const AVCodec* codec = avcodec_find_decoder(par->codec_id);
  AVCodecContext* decoder = codec ? avcodec_alloc_context3(codec) : nullptr;
  if (decoder == nullptr || avcodec_parameters_to_context(decoder, par) < 0 ||
      avcodec_open2(decoder, codec, nullptr) < 0) {
    avcodec_free_context(&decoder);
    avformat_close_input(&format);
    Fail(file, "cannot open the decoder");
  }
  AVPacket* packet = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  auto receive = [&] {
    while (avcodec_receive_frame(decoder, frame) == 0) {
      if (p.decoded_frames == luma_frame) {
        auto keep = [&](int plane, int w, int h,
                        std::vector<std::uint8_t>& to) {
          to.resize(static_cast<std::size_t>(w) * h);
          for (int y = 0; y < h; ++y) {
            const std::uint8_t* row =
                frame->data[plane] +
                static_cast<long>(y) * frame->linesize[plane];
            std::copy(row, row + w, to.begin() + static_cast<long>(y) * w);
          }
        };
        keep(0, frame->width, frame->height, p.luma);
        if (frame->format == AV_PIX_FMT_YUV420P) {
          keep(1, frame->width / 2, frame->height / 2, p.cb);
          keep(2, frame->width / 2, frame->height / 2, p.cr);
        }
      }
      ++p.decoded_frames;
      av_frame_unref(frame);
    }
  };
  while (av_read_frame(format, packet) >= 0) {
    if (packet->stream_index == index) avcodec_send_packet(decoder, packet);
    av_packet_unref(packet);
    receive();
  }
  avcodec_send_packet(decoder, nullptr);
  receive();
  av_frame_free(&frame);
  av_packet_free(&packet);
  avcodec_free_context(&decoder);
  avformat_close_input(&format);
  p.moov_before_mdat = MoovBeforeMdat(file);
  return p;
}

}  // namespace rfpt::render::testing
