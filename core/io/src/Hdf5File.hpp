#pragma once
// Small HDF5 helpers shared by the SPH and DEM checkpoints (private to landslide_io): scoped handles,
// datasets and attributes with checked errors, and the in-memory file written out atomically.
#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "landslide/Types.hpp"
#include "landslide/io/Checkpoint.hpp"

namespace landslide::io::detail {

// Closes an HDF5 handle when it leaves scope.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&&) = delete;
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void quietHdf5();

void writeDataset(hid_t file, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols);
// Throws unless the dataset exists with `rows` x `cols` (cols 1: a column); checked before any
// allocation, so a damaged count cannot ask for more memory than the file holds.
void requireShape(hid_t file, const std::filesystem::path& path, const char* name, hsize_t rows, hsize_t cols);
// Reads a dataset whose shape requireShape() has accepted into `out` (room for all of it).
void readCheckedDataset(hid_t file, const std::filesystem::path& path, const char* name, hid_t type, void* out);
template <class T>
void readDataset(hid_t file, const std::filesystem::path& path, const char* name, hid_t type, std::vector<T>& out,
                 hsize_t rows, hsize_t cols) {
  requireShape(file, path, name, rows, cols);
  out.resize(rows * cols);
  readCheckedDataset(file, path, name, type, out.data());
}
// Rows of a dataset; 0 when it is missing.
hsize_t datasetRows(hid_t file, const char* name);

// Groups: a checkpoint of several parts keeps each part under its own name.
bool hasLink(hid_t loc, const char* name);
Handle createGroup(hid_t loc, const char* name);
Handle openGroup(hid_t loc, const std::filesystem::path& path, const char* name);  // throws when missing

void writeString(hid_t loc, const char* name, const std::string& value);
std::string readString(hid_t loc, const std::filesystem::path& path, const char* name);
// Text of any length as a byte dataset (an attribute holds at most 64 KiB).
void writeText(hid_t loc, const char* name, const std::string& value);
std::string readText(hid_t loc, const std::filesystem::path& path, const char* name);
void writeScalarRaw(hid_t loc, const char* name, hid_t type, const void* value);
void readScalarRaw(hid_t loc, const std::filesystem::path& path, const char* name, hid_t type, void* value);
template <class T>
void writeScalar(hid_t loc, const char* name, hid_t type, T value) {
  writeScalarRaw(loc, name, type, &value);
}
template <class T>
T readScalar(hid_t loc, const std::filesystem::path& path, const char* name, hid_t type) {
  T v{};
  readScalarRaw(loc, path, name, type, &v);
  return v;
}

std::vector<double> flatten(const std::vector<Vec3>& v);
std::vector<Vec3> unflatten3(const std::vector<double>& flat);
void writeVec3s(hid_t file, const char* name, const std::vector<Vec3>& v);
void readVec3s(hid_t file, const std::filesystem::path& path, const char* name, std::vector<Vec3>& out, hsize_t rows);

// Builds an HDF5 file in memory (the core driver, no backing store), lets `fill` write into it, and
// writes the image to `path` through a temporary file and a rename. A full disk then fails a plain
// write that we check and clean up, and never leaves HDF5 holding a half-written file it would try to
// close again at exit; an existing file is replaced only by a complete one.
void writeFileImage(const std::filesystem::path& path, const std::function<void(hid_t)>& fill);

// Opens a checkpoint for reading after checking it exists, is HDF5 and has our `format` attribute;
// returns the open file and the format name.
struct OpenedCheckpoint {
  Handle file;
  std::string format;
};
OpenedCheckpoint openCheckpoint(const std::filesystem::path& path);

}  // namespace landslide::io::detail
