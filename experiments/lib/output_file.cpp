#include "experiments/lib/output_file.h"

#include <algorithm>
#include <cerrno>
#include <csignal>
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

void remove_stale_temporaries(const std::filesystem::path& folder, const std::vector<std::string>& names) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  std::vector<std::filesystem::path> doomed;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec)) {
    const std::string name = entry.path().filename().string();
    const auto tmp = name.rfind(".tmp.");
    if (tmp == std::string::npos || tmp == 0) continue;
    if (!names.empty() && std::find(names.begin(), names.end(), name.substr(0, tmp)) == names.end()) continue;
    const std::string digits = name.substr(tmp + 5);
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) continue;
    const pid_t pid = static_cast<pid_t>(std::stol(digits));
    if (pid > 0 && ::kill(pid, 0) != 0 && errno == ESRCH) doomed.push_back(entry.path());
  }
  for (const auto& p : doomed) std::filesystem::remove(p, ec);
}

}  // namespace rli
