#include "sim_publisher/camera/png_writer.h"

#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace vpf::sim {

void write_png(const std::string& file, const uint8_t* rgb, int w, int h) {
  if (rgb == nullptr || w <= 0 || h <= 0) {
    throw std::invalid_argument("write_png: need a buffer and a positive size for '" + file + "'");
  }
  // The header only reads the caller's bytes; const_cast because cv::Mat has no const view.
  const cv::Mat image(h, w, CV_8UC3, const_cast<uint8_t*>(rgb));
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);  // imwrite expects OpenCV's BGR order
  bool written = false;
  try {
    written = cv::imwrite(file, bgr);
  } catch (const cv::Exception& e) {  // e.g. no encoder for the file's extension
    throw std::runtime_error("write_png: cannot write '" + file + "': " + e.what());
  }
  if (!written) {
    throw std::runtime_error("write_png: cannot write '" + file + "' (does the folder exist and is it writable?)");
  }
}

}  // namespace vpf::sim
