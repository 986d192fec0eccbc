#pragma once
// Files are written to a temporary name beside their target and renamed over it, so a reader
// (or a crash) never sees half a file.
#include <filesystem>
#include <string>

namespace landslide::app {

std::filesystem::path temporarySibling(const std::filesystem::path& target);
void writeFileAtomically(const std::filesystem::path& target, const std::string& content);
// Renames `temporary` onto `target`; throws std::runtime_error naming both on failure.
void commitFile(const std::filesystem::path& temporary, const std::filesystem::path& target);

}  // namespace landslide::app
