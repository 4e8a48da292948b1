// The H.264 MP4 writer on FFmpeg's libraries (libavcodec, libavformat,
// libswscale).
#include "render/video_writer.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include "render/render_error.h"
#include "render/video_options.h"

namespace rfpt::render {
namespace {

std::string AvError(int averror) {
  char text[AV_ERROR_MAX_STRING_SIZE] = "";
  av_strerror(averror, text, sizeof(text));
  return text;
}

}  // namespace

void VideoWriter::Fail(const std::string& what, int averror) const {
  throw RenderError("cannot write " + shown_as_ + ": " + what +
                    (averror < 0 ? " (" + AvError(averror) + ")" : ""));
}

VideoWriter::VideoWriter(const std::filesystem::path& file,
                         const std::string& shown_as,
                         const EncoderSettings& settings)
    : shown_as_(shown_as), settings_(settings) {
  const int w = settings.width;
  const int h = settings.height;
  // x264 and the muxer chat at AV_LOG_INFO on stderr; keep warnings only.
  if (av_log_get_level() > AV_LOG_WARNING) av_log_set_level(AV_LOG_WARNING);
  // A constructor that throws runs no destructor: free what was allocated.
  try {
    // The container is named: the temporary file has no .mp4 suffix.
    int err =
        avformat_alloc_output_context2(&format_, nullptr, "mp4", file.c_str());
    if (err < 0 || format_ == nullptr) Fail("cannot create the MP4 muxer", err);

    const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
    if (codec == nullptr) Fail("FFmpeg has no libx264 encoder", 0);
    codec_ = avcodec_alloc_context3(codec);
    if (codec_ == nullptr) Fail("cannot allocate the encoder", AVERROR(ENOMEM));
    codec_->width = w;
    codec_->height = h;
    // yuv420p: the only H.264 pixel format every player decodes.
    codec_->pix_fmt = AV_PIX_FMT_YUV420P;
    codec_->time_base = AVRational{1, settings.fps};
    codec_->framerate = AVRational{settings.fps, 1};
    // A key frame every 2 s keeps seeking snappy.
    codec_->gop_size = 2 * settings.fps;
    codec_->thread_count = settings.threads;
    // swscale below converts to BT.709 in limited range; tag the stream so.
    codec_->colorspace = AVCOL_SPC_BT709;
    codec_->color_primaries = AVCOL_PRI_BT709;
    codec_->color_trc = AVCOL_TRC_BT709;
    codec_->color_range = AVCOL_RANGE_MPEG;
    if (format_->oformat->flags & AVFMT_GLOBALHEADER) {
      codec_->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    AVDictionary* codec_options = nullptr;
    av_dict_set(&codec_options, "preset", settings.preset.c_str(), 0);
    av_dict_set(&codec_options, "crf", std::to_string(settings.crf).c_str(), 0);
    err = avcodec_open2(codec_, codec, &codec_options);
    av_dict_free(&codec_options);
    if (err < 0) Fail("cannot open the libx264 encoder", err);

    stream_ = avformat_new_stream(format_, nullptr);
    if (stream_ == nullptr)
      Fail("cannot create the video stream", AVERROR(ENOMEM));
    stream_->time_base = codec_->time_base;
    stream_->avg_frame_rate = codec_->framerate;
    err = avcodec_parameters_from_context(stream_->codecpar, codec_);
    if (err < 0) Fail("cannot set the stream parameters", err);

    err = avio_open(&format_->pb, file.c_str(), AVIO_FLAG_WRITE);
    if (err < 0) Fail("cannot open the file", err);
    AVDictionary* mux_options = nullptr;
    av_dict_set(&mux_options, "movflags", "+faststart", 0);
    err = avformat_write_header(format_, &mux_options);
    av_dict_free(&mux_options);
    if (err < 0) Fail("cannot write the MP4 header", err);

    frame_ = av_frame_alloc();
    packet_ = av_packet_alloc();
    if (frame_ == nullptr || packet_ == nullptr)
      Fail("out of memory", AVERROR(ENOMEM));
    frame_->format = codec_->pix_fmt;
    frame_->width = w;
    frame_->height = h;
    err = av_frame_get_buffer(frame_, 0);
    if (err < 0) Fail("cannot allocate a video frame", err);

    // Same size in and out: the scaler only converts colours and averages each
    // 2x2 block into its chroma sample (bilinear; point sampling would fringe
    // the coloured text, for 1.4 ms less per 1920x720 frame).
    sws_ = sws_getContext(w, h, AV_PIX_FMT_BGRA, w, h, AV_PIX_FMT_YUV420P,
                          SWS_BILINEAR, nullptr, nullptr, nullptr);
    if (sws_ == nullptr) Fail("cannot create the BGRA to YUV converter", 0);
    const int* bt709 = sws_getCoefficients(SWS_CS_ITU709);
    sws_setColorspaceDetails(sws_, bt709, /*srcRange=*/1, bt709, /*dstRange=*/0,
                             0, 1 << 16, 1 << 16);
  } catch (...) {
    Release();
    throw;
  }
}

VideoWriter::~VideoWriter() { Release(); }

void VideoWriter::Release() {
  sws_freeContext(sws_);
  sws_ = nullptr;
  av_packet_free(&packet_);
  av_frame_free(&frame_);
  avcodec_free_context(&codec_);
  if (format_ != nullptr) {
    if (format_->pb != nullptr) avio_closep(&format_->pb);
    avformat_free_context(format_);
    format_ = nullptr;
  }
}

void VideoWriter::WriteFrame(const unsigned char* bgra_bottom_up) {
  int err = av_frame_make_writable(frame_);
  if (err < 0) Fail("cannot reuse the video frame", err);
  const int stride = kBytesPerPixel * settings_.width;
  const uint8_t* last_row =
      bgra_bottom_up + static_cast<long>(settings_.height - 1) * stride;
  const int negative_stride = -stride;
  sws_scale(sws_, &last_row, &negative_stride, 0, settings_.height,
            frame_->data, frame_->linesize);
  frame_->pts = frames_;
  err = avcodec_send_frame(codec_, frame_);
  if (err < 0) Fail("cannot encode frame " + std::to_string(frames_), err);
  ++frames_;
  Drain(false);
}

void VideoWriter::Drain(bool flushing) {
  for (;;) {
    int err = avcodec_receive_packet(codec_, packet_);
    if (err == AVERROR(EAGAIN) || err == AVERROR_EOF) {
      if (err == AVERROR(EAGAIN) && flushing)
        Fail("the encoder did not flush", err);
      return;
    }
    if (err < 0) Fail("cannot encode the video", err);
    // Every frame lasts one tick of 1/fps. The muxer derives the track's (and
    // so the file's) duration from the last packet's duration, so a packet
    // without one would shorten the video by a frame.
    if (packet_->duration <= 0) packet_->duration = 1;
    av_packet_rescale_ts(packet_, codec_->time_base, stream_->time_base);
    packet_->stream_index = stream_->index;
    // The muxer takes over the packet's reference.
    err = av_interleaved_write_frame(format_, packet_);
    if (err < 0) Fail("cannot write a video packet", err);
  }
}

void VideoWriter::Finish() {
  if (finished_) return;
  int err = avcodec_send_frame(codec_, nullptr);
  if (err < 0) Fail("cannot flush the encoder", err);
  Drain(true);
  err = av_write_trailer(format_);
  if (err < 0) Fail("cannot finish the MP4 file", err);
  if (format_->pb->error < 0) Fail("write error", format_->pb->error);
  err = avio_closep(&format_->pb);
  if (err < 0) Fail("cannot close the file", err);
  finished_ = true;
}

}  // namespace rfpt::render
