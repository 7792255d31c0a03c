#pragma once
// RAII wrappers over the HDF5 C API. One File owns one open HDF5 file; datasets
// and attributes are addressed by slash-separated paths ("timeseries/isi/12"), groups are created
// on demand. Serial access uses HDF5's default driver; passing an MPI communicator opens the file
// through the MPI-IO driver (H5Pset_fapl_mpio), in which case every call that creates an object
// (group, dataset, attribute) is collective over that communicator, as HDF5 requires.
//
// Arrays are stored row-major (C order, as h5py/numpy see them). Every numeric dataset carries a
// `units` attribute (docs/architecture.md, Conventions). HDF5's automatic error printing is switched off;
// failures become exceptions: InputError when the file's content is not what the caller needs
// (missing file, missing dataset/attribute, wrong shape, non-numeric type), Error otherwise. Every
// message names the file and the object.
// Only MPI's C API is used: keep Open MPI's / MPICH's deprecated C++ bindings out.
#ifndef OMPI_SKIP_MPICXX
#define OMPI_SKIP_MPICXX 1
#endif
#ifndef MPICH_SKIP_MPICXX
#define MPICH_SKIP_MPICXX 1
#endif
#include <hdf5.h>
#include <mpi.h>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ttlsim::io {

using Shape = std::vector<std::size_t>;

// Row-major N-D float64 array as read from a dataset.
struct Array {
  std::vector<double> data;
  Shape shape;
  std::size_t size() const { return data.size(); }
  std::size_t rank() const { return shape.size(); }
};

// Owns one HDF5 identifier and closes it with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = H5I_INVALID_HID; }
  Handle& operator=(Handle&& o) noexcept;
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  void reset();

 private:
  hid_t id_ = H5I_INVALID_HID;
};

enum class Mode {
  read,        // existing file, read-only
  read_write,  // existing file, read and write
  truncate,    // create, replacing any existing file
  create_new,  // create, failing if the file exists
};

class File {
 public:
  // Create a file (Mode::truncate or Mode::create_new). With comm, opens it through MPI-IO.
  static File create(const std::string& path, Mode mode = Mode::truncate, const MPI_Comm* comm = nullptr);
  // Create a file in memory only (HDF5's core driver); path names it in messages. image() gives its
  // bytes, which the caller writes itself (and so sees every write error of the file system).
  // user_block > 0 (a power of two ≥ 512) reserves that many bytes in front of the superblock for
  // the caller's own use; HDF5 never reads or writes them (they are not part of the image).
  static File create_in_memory(const std::string& path, std::size_t user_block = 0);
  // Open an existing file (Mode::read or Mode::read_write); a missing file is an InputError.
  static File open(const std::string& path, Mode mode = Mode::read, const MPI_Comm* comm = nullptr);
  // Open, read-only, a file whose bytes were read elsewhere (HDF5's core driver on a copy of
  // bytes); name labels it in messages. Not an HDF5 image: an InputError naming it.
  static File open_image(const std::string& bytes, const std::string& name);

  File(File&&) noexcept = default;
  File& operator=(File&&) noexcept = default;
  ~File();
  // Flush and close now (also done by the destructor, which cannot report errors).
  void close();

  const std::string& path() const { return path_; }
  hid_t id() const { return file_.get(); }
  bool parallel() const { return parallel_; }
  void flush() const;
  // The bytes of the file from its superblock on (HDF5's file image: the user block is not part of it).
  std::string image() const;

  // --- structure -----------------------------------------------------------------------------
  // True when every component of path exists (a group, dataset or named type). "/" exists.
  bool exists(const std::string& path) const;
  bool is_group(const std::string& path) const;
  bool is_dataset(const std::string& path) const;
  // Create the group and any missing parents; an existing group is fine.
  void create_group(const std::string& path);
  // Names of the direct children of a group, in name order.
  std::vector<std::string> children(const std::string& group = "/") const;
  // Remove the link (dataset or group) at path; its space is not reclaimed (HDF5 limitation).
  void remove(const std::string& path);

  // --- float64 datasets ---------------------------------------------------------------------
  // Write a dataset of the given shape (row-major data); an existing dataset at path is replaced.
  void write(const std::string& path, const double* data, const Shape& shape, const std::string& units);
  void write(const std::string& path, const std::vector<double>& data, const std::string& units);
  void write(const std::string& path, const Array& a, const std::string& units);
  // Eigen matrices are stored with shape (rows, cols) in row-major order.
  void write(const std::string& path, const Eigen::MatrixXd& m, const std::string& units);

  Shape shape(const std::string& path) const;
  // Read any numeric dataset as float64. expected: required shape, std::nullopt entries free.
  Array read(const std::string& path, const std::vector<std::optional<std::size_t>>& expected = {}) const;
  // Read a 1-D dataset (shape (N)).
  std::vector<double> read_vector(const std::string& path) const;
  // Read a 2-D dataset into an Eigen matrix of shape (rows, cols).
  Eigen::MatrixXd read_matrix(const std::string& path) const;

  // Preallocate a float64 dataset and write / read blocks of rows (first index) into it.
  void create_dataset(const std::string& path, const Shape& shape, const std::string& units);
  void write_rows(const std::string& path, std::size_t first_row, const double* data, std::size_t n_rows);
  Array read_rows(const std::string& path, std::size_t first_row, std::size_t n_rows) const;

  // --- int64 and string datasets ------------------------------------------------------------
  void write_int64(const std::string& path, const std::vector<std::int64_t>& data, const Shape& shape,
                   const std::string& units);
  void write_int64(const std::string& path, const std::vector<std::int64_t>& data, const std::string& units);
  std::vector<std::int64_t> read_int64(const std::string& path, Shape* shape = nullptr) const;
  // Scalar variable-length UTF-8 string (what h5py writes for a Python str).
  void write_string(const std::string& path, const std::string& value);
  std::string read_string(const std::string& path) const;

  // --- attributes on any object ("/" = root) ------------------------------------------------
  bool has_attr(const std::string& object, const std::string& name) const;
  std::vector<std::string> attr_names(const std::string& object) const;
  void set_attr(const std::string& object, const std::string& name, double value);
  void set_attr(const std::string& object, const std::string& name, std::int64_t value);
  void set_attr(const std::string& object, const std::string& name, int value) {
    set_attr(object, name, static_cast<std::int64_t>(value));
  }
  void set_attr(const std::string& object, const std::string& name, const std::string& value);
  void set_attr(const std::string& object, const std::string& name, const char* value) {
    set_attr(object, name, std::string(value));
  }
  void set_attr(const std::string& object, const std::string& name, const std::vector<double>& values);

  // Numeric attributes are converted from any stored integer/float type; a scalar or a
  // one-element array is accepted for the scalar readers.
  double attr_double(const std::string& object, const std::string& name) const;
  std::int64_t attr_int(const std::string& object, const std::string& name) const;
  std::string attr_string(const std::string& object, const std::string& name) const;
  std::vector<double> attr_doubles(const std::string& object, const std::string& name) const;

  // The mandatory `units` attribute of a dataset (or group).
  void set_units(const std::string& object, const std::string& units) { set_attr(object, "units", units); }
  std::string units(const std::string& object) const { return attr_string(object, "units"); }

 private:
  File(std::string path, Handle file, bool parallel);
  Handle open_object(const std::string& path) const;
  Handle open_dataset(const std::string& path) const;
  Handle open_attribute(const std::string& object, const std::string& name) const;
  void ensure_parent(const std::string& path);
  Handle create_dataset_raw(const std::string& path, hid_t type, const Shape& shape);
  void write_attr_raw(const std::string& object, const std::string& name, hid_t type, hid_t space,
                      const void* data);
  std::string where(const std::string& object) const;

  std::string path_;
  Handle file_;
  bool parallel_ = false;
};

// Turn HDF5's automatic error-stack printing off for the calling thread (File does it as well).
void silence_hdf5_errors();

}  // namespace ttlsim::io
