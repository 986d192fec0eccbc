#include "AtomicFile.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

namespace landslide::app {

std::filesystem::path temporarySibling(const std::filesystem::path& target) {
  return target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
}

void commitFile(const std::filesystem::path& temporary, const std::filesystem::path& target) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error("cannot write " + target.string() + ": " + ec.message());
  }
}

void writeFileAtomically(const std::filesystem::path& target, const std::string& content) {
  const auto tmp = temporarySibling(target);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw std::runtime_error("cannot write " + target.string() + " (disk full or not writable?)");
    }
  }
  commitFile(tmp, target);
}

}  // namespace landslide::app
