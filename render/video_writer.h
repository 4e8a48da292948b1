// An in-process H.264 MP4 writer on FFmpeg's libraries (libavcodec,
// libavformat, libswscale).
#pragma once

#include <filesystem>
#include <string>

struct AVCodecContext;
struct AVFormatContext;
struct AVFrame;
struct AVPacket;
struct AVStream;
struct SwsContext;

namespace rfpt::render {

struct EncoderSettings {
  int width = 0;   // even
  int height = 0;  // even
  int fps = 30;    // the stream's time base is 1/fps, frame i has pts i
  std::string preset = "faster";  // libx264 preset
  int crf = 23;                   // libx264 constant rate factor
  int threads = 0;                // libx264 threads; 0 lets x264 choose
};

// Encodes RGB frames as libx264 yuv420p into an MP4 whose index (moov) is at
// the front
// (+faststart), so players can start before the whole file has arrived.
class VideoWriter {
 public:
  // Opens `file` for writing (truncating it); `shown_as` names the output in
  // messages. Throws RenderError.
  VideoWriter(const std::filesystem::path& file, const std::string& shown_as,
              const EncoderSettings& settings);
  ~VideoWriter();
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Appends one frame of width x height BGRA pixels (video_options.h) whose
  // rows run bottom-up, as glReadPixels returns them (the flip is free:
  // swscale reads with a negative stride).
  void WriteFrame(const unsigned char* bgra_bottom_up);

  // Flushes the encoder and writes the trailer: the file is then complete.
  void Finish();

  long frames_written() const { return frames_; }

 private:
  [[noreturn]] void Fail(const std::string& what, int averror) const;
  void Drain(bool flushing);
  void Release();  // frees every FFmpeg object; safe on a half-built writer

  std::string shown_as_;
  EncoderSettings settings_;
  AVFormatContext* format_ = nullptr;
  AVCodecContext* codec_ = nullptr;
  AVStream* stream_ = nullptr;
  AVFrame* frame_ = nullptr;
  AVPacket* packet_ = nullptr;
  SwsContext* sws_ = nullptr;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace rfpt::render
