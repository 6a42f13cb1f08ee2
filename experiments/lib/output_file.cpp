#include "experiments/lib/output_file.h"

#include <stdexcept>
#include <system_error>
#include <unistd.h>

namespace rli {

OutputFile::OutputFile(std::filesystem::path path) : path_(std::move(path)) {
  std::error_code ec;
  if (path_.has_parent_path()) std::filesystem::create_directories(path_.parent_path(), ec);
  if (ec) throw std::runtime_error("cannot create folder '" + path_.parent_path().string() + "': " + ec.message());
  temporary_ = path_;
  temporary_ += ".tmp." + std::to_string(::getpid());
  out_.open(temporary_, std::ios::out | std::ios::trunc);
  if (!out_) throw std::runtime_error("cannot write '" + path_.string() + "' (folder not writable?)");
  out_.precision(17);
}

OutputFile::~OutputFile() {
  if (!committed_) {
    out_.close();
    std::error_code ec;
    std::filesystem::remove(temporary_, ec);
  }
}

void OutputFile::commit() {
  out_.flush();
  if (!out_) throw std::runtime_error("error writing '" + path_.string() + "'");
  out_.close();
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) throw std::runtime_error("cannot move '" + temporary_.string() + "' into place: " + ec.message());
  committed_ = true;
}

}  // namespace rli
