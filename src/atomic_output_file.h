// Copyright (c) 2026 The Intrinsic_simplification developers.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// An output file of the command-line tool, written under a temporary name in its own directory
// and renamed over its path only once complete: a failed run leaves neither a half-written file
// nor a clobbered older one (rename() within a directory replaces the name in one step). POSIX.
#ifndef INTRINSIC_SIMPLIFY_ATOMIC_OUTPUT_FILE_H
#define INTRINSIC_SIMPLIFY_ATOMIC_OUTPUT_FILE_H

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>
#include <unistd.h>

namespace point_set_file {

class Atomic_output_file
{
  std::string path_, role_, temporary_;
  std::ofstream stream_;
  bool committed_ = false;

  std::runtime_error failure(const std::string& why) const
  {
    return std::runtime_error("cannot open " + role_ + " file '" + path_ + "' for writing: " + why);
  }

public:
  // Creates the temporary file now, so that an unwritable place is refused before the computation.
  // role: "output" or "report", for the messages.
  Atomic_output_file(const std::string& path, const std::string& role) : path_(path), role_(role)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    if (fs::is_directory(st)) throw failure("it is a directory; give a file name");
    if (fs::exists(st) && ::access(path.c_str(), W_OK) != 0)
      throw failure(std::string("it exists and is not writable (") + std::strerror(errno) + "); it is left as it is");
    const fs::path target(path);
    const std::string directory = target.has_parent_path() ? target.parent_path().string() : std::string(".");
    std::string name = directory + "/." + target.filename().string() + ".tmp-XXXXXX";
    std::vector<char> buffer(name.begin(), name.end());
    buffer.push_back('\0');
    const int fd = ::mkstemp(buffer.data());
    if (fd < 0) throw failure("cannot create a file in '" + directory + "': " + std::strerror(errno));
    temporary_ = buffer.data();
    // mkstemp() makes the file private (0600); give it the mode a plain creation would have, or
    // the mode of the file it replaces.
    const mode_t mask = ::umask(0);
    ::umask(mask);
    struct stat old;
    ::fchmod(fd, ::stat(path.c_str(), &old) == 0 ? (old.st_mode & 07777) : (0666 & ~mask));
    ::close(fd);
    stream_.open(temporary_, std::ios::binary | std::ios::trunc);
    if (!stream_) {
      const std::string why = std::strerror(errno);
      std::remove(temporary_.c_str());
      throw failure(why);
    }
  }

  Atomic_output_file(const Atomic_output_file&) = delete;
  Atomic_output_file& operator=(const Atomic_output_file&) = delete;

  ~Atomic_output_file()
  {
    if (!committed_) {
      stream_.close();
      std::remove(temporary_.c_str());
    }
  }

  std::ostream& stream() { return stream_; }
  const std::string& path() const { return path_; }

  // Flushes, closes and renames the temporary over the path; throws with the reason on failure
  // (the temporary is then removed by the destructor).
  void commit()
  {
    stream_.flush();
    stream_.close();
    if (stream_.fail()) throw std::runtime_error("cannot write " + role_ + " file '" + path_ + "' (disk full?)");
    if (std::rename(temporary_.c_str(), path_.c_str()) != 0)
      throw std::runtime_error("cannot write " + role_ + " file '" + path_ + "': " + std::strerror(errno));
    committed_ = true;
  }
};

}  // namespace point_set_file

#endif  // INTRINSIC_SIMPLIFY_ATOMIC_OUTPUT_FILE_H
