#include "Hdf5File.hpp"

#include <unistd.h>

#include <fstream>

namespace landslide::io::detail {

void quietHdf5() { H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); }

void writeDataset(hid_t file, const char* name, hid_t type, const void* data, hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  Handle space(H5Screate_simple(cols == 1 ? 1 : 2, dims, nullptr), H5Sclose);
  Handle set(H5Dcreate2(file, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
  if (!set.ok() || H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    throw CheckpointError(std::string("cannot write dataset ") + name);
}

void requireShape(hid_t file, const std::filesystem::path& path, const char* name, hsize_t rows, hsize_t cols) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0)
    throw CheckpointError(path.string() + ": checkpoint has no dataset '" + name + "'");
  Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw CheckpointError(path.string() + ": checkpoint has no dataset '" + name + "'");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  hsize_t dims[2] = {0, 0};
  if (rank < 1 || rank > 2 || H5Sget_simple_extent_dims(space.get(), dims, nullptr) != rank || dims[0] != rows ||
      (rank == 2 && dims[1] != cols) || (rank == 1 && cols != 1))
    throw CheckpointError(path.string() + ": dataset '" + name + "' has the wrong shape");
}

void readCheckedDataset(hid_t file, const std::filesystem::path& path, const char* name, hid_t type, void* out) {
  Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    throw CheckpointError(path.string() + ": cannot read dataset '" + name + "' (truncated file?)");
}

hsize_t datasetRows(hid_t file, const char* name) {
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return 0;
  Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  if (!set.ok()) return 0;
  Handle space(H5Dget_space(set.get()), H5Sclose);
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_ndims(space.get()) > 2) return 0;
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return dims[0];
}

bool hasLink(hid_t loc, const char* name) { return H5Lexists(loc, name, H5P_DEFAULT) > 0; }

Handle createGroup(hid_t loc, const char* name) {
  Handle g(H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) throw CheckpointError(std::string("cannot write group ") + name);
  return g;
}

Handle openGroup(hid_t loc, const std::filesystem::path& path, const char* name) {
  if (!hasLink(loc, name)) throw CheckpointError(path.string() + ": checkpoint has no group '" + name + "'");
  Handle g(H5Gopen2(loc, name, H5P_DEFAULT), H5Gclose);
  if (!g.ok()) throw CheckpointError(path.string() + ": checkpoint's '" + name + "' is not a group");
  return g;
}

void writeString(hid_t loc, const char* name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(loc, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr.get(), type.get(), value.c_str()) < 0)
    throw CheckpointError(std::string("cannot write attribute ") + name);
}

std::string readString(hid_t loc, const std::filesystem::path& path, const char* name) {
  Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok()) throw CheckpointError(path.string() + ": checkpoint has no attribute '" + name + "'");
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING)
    throw CheckpointError(path.string() + ": attribute '" + name + "' is not a string");
  const size_t size = H5Tget_size(type.get());
  std::vector<char> buf(size + 1, '\0');
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(mem.get(), size);
  if (H5Aread(attr.get(), mem.get(), buf.data()) < 0)
    throw CheckpointError(path.string() + ": cannot read attribute '" + name + "'");
  return std::string(buf.data());
}

void writeText(hid_t loc, const char* name, const std::string& value) {
  std::vector<std::uint8_t> bytes(value.begin(), value.end());
  bytes.push_back(0);  // never an empty dataset
  writeDataset(loc, name, H5T_NATIVE_UINT8, bytes.data(), bytes.size(), 1);
}

std::string readText(hid_t loc, const std::filesystem::path& path, const char* name) {
  const hsize_t n = datasetRows(loc, name);
  if (n == 0) throw CheckpointError(path.string() + ": checkpoint has no text dataset '" + name + "'");
  std::vector<std::uint8_t> bytes;
  readDataset(loc, path, name, H5T_NATIVE_UINT8, bytes, n, 1);
  if (bytes.back() != 0) throw CheckpointError(path.string() + ": text dataset '" + name + "' is not terminated");
  return std::string(bytes.begin(), bytes.end() - 1);
}

void writeScalarRaw(hid_t loc, const char* name, hid_t type, const void* value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(loc, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr.get(), type, value) < 0)
    throw CheckpointError(std::string("cannot write attribute ") + name);
}

void readScalarRaw(hid_t loc, const std::filesystem::path& path, const char* name, hid_t type, void* value) {
  Handle attr(H5Aopen(loc, name, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Aread(attr.get(), type, value) < 0)
    throw CheckpointError(path.string() + ": checkpoint has no readable attribute '" + name + "'");
}

std::vector<double> flatten(const std::vector<Vec3>& v) {
  std::vector<double> out(3 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) out[3 * i + k] = v[i][k];
  return out;
}

std::vector<Vec3> unflatten3(const std::vector<double>& flat) {
  std::vector<Vec3> out(flat.size() / 3);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]);
  return out;
}

void writeVec3s(hid_t file, const char* name, const std::vector<Vec3>& v) {
  writeDataset(file, name, H5T_NATIVE_DOUBLE, flatten(v).data(), v.size(), 3);
}

void readVec3s(hid_t file, const std::filesystem::path& path, const char* name, std::vector<Vec3>& out, hsize_t rows) {
  std::vector<double> flat;
  readDataset(file, path, name, H5T_NATIVE_DOUBLE, flat, rows, 3);
  out = unflatten3(flat);
}

void writeFileImage(const std::filesystem::path& path, const std::function<void(hid_t)>& fill) {
  quietHdf5();
  std::vector<char> image;
  {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
    if (!fapl.ok() || H5Pset_fapl_core(fapl.get(), 1 << 20, 0) < 0)
      throw CheckpointError("cannot create checkpoint " + path.string() + " (HDF5 core driver)");
    Handle file(H5Fcreate(path.filename().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), H5Fclose);
    if (!file.ok()) throw CheckpointError("cannot create checkpoint " + path.string());
    fill(file.get());
    if (H5Fflush(file.get(), H5F_SCOPE_GLOBAL) < 0) throw CheckpointError("cannot write checkpoint " + path.string());
    const ssize_t size = H5Fget_file_image(file.get(), nullptr, 0);
    if (size <= 0) throw CheckpointError("cannot write checkpoint " + path.string() + " (no file image)");
    image.resize(static_cast<std::size_t>(size));
    if (H5Fget_file_image(file.get(), image.data(), image.size()) != size)
      throw CheckpointError("cannot write checkpoint " + path.string() + " (no file image)");
  }
  // (Appended piecewise: GCC 12 warns falsely, -Wrestrict, on "." + std::string.)
  std::string tmp_name(".");
  tmp_name += path.filename().string();
  tmp_name += ".tmp";
  tmp_name += std::to_string(::getpid());
  const auto tmp = path.parent_path() / tmp_name;
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(image.data(), static_cast<std::streamsize>(image.size()));
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp, ec);
      throw CheckpointError("cannot write checkpoint " + path.string() + " (disk full or not writable?)");
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw CheckpointError("cannot write checkpoint " + path.string() + ": " + ec.message());
  }
}

OpenedCheckpoint openCheckpoint(const std::filesystem::path& path) {
  quietHdf5();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw CheckpointError(path.string() + ": no such checkpoint file");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw CheckpointError(path.string() + ": not an HDF5 checkpoint (or the file is truncated)");
  OpenedCheckpoint c{Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose), ""};
  if (!c.file.ok()) throw CheckpointError(path.string() + ": cannot open the checkpoint (truncated or damaged file?)");
  if (H5Aexists(c.file.get(), "format") <= 0)
    throw CheckpointError(path.string() + ": an HDF5 file, but not a landslide checkpoint");
  c.format = readString(c.file.get(), path, "format");
  return c;
}

}  // namespace landslide::io::detail
