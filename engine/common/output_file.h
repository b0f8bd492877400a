// Files the engine writes for the user (--csv, report files): a short write
// is never success. Each file is written to a temporary name beside it and
// renamed into place once every byte is written and the file is closed, so
// a failed write (a full disk, an I/O error) leaves the previous file whole
// and no partial one.
#pragma once

#include <stdexcept>
#include <string>

namespace jumpsweep {

// The output path cannot be used as given (a FIFO, a device, a directory,
// or a file where a folder is needed): nothing was written. Exit code 2.
class OutputPathError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// Writing failed (disk full, I/O error, read-only storage, no permission):
// the message names the file and the reason. Exit code 4.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws OutputPathError unless `path` is absent or a regular file (after
// symbolic links). `what` names it in the message ("--csv file").
void CheckOutputPath(const std::string& path, const std::string& what);

// Writes `text` to `path` (CheckOutputPath first) through a temporary file
// in the same folder and rename(2). Throws OutputError naming `path`
// (OutputPathError when its folder does not exist).
void WriteFileAtomically(const std::string& path, const std::string& text,
                         const std::string& what = "file");

// Creates `dir` and its parents. Throws OutputPathError when it or a parent
// exists and is not a folder, OutputError when it cannot be created.
void CreateOutputDirectory(const std::string& dir, const std::string& what);

}  // namespace jumpsweep
