#pragma once
// Reading and writing whole text files, with errors that name the file (graspsim::Error, exit 2
// on the command line) instead of std::filesystem's exceptions.
//
// Writes are atomic: the text goes to a temporary file next to the target, which is then renamed
// over it. A reader (or a second run writing the same file) sees either the old file or the new
// one, never a mix of two runs' bytes or a half-written file.

#include <string>

namespace graspsim {

/// Writes `text` to `path` through a temporary file and a rename. Throws Error naming `path`
/// when the directory is missing, `path` is a directory, or the write or rename fails.
void writeTextFile(const std::string& path, const std::string& text);

/// The whole file. Throws Error naming `path` when it is missing, a directory or unreadable;
/// `what` names the kind of file in the message ("plan file", "contacts file").
std::string readTextFile(const std::string& path, const std::string& what = "file");

/// Removes a file a run is about to replace, so that a run that fails part-way leaves no earlier
/// run's output beside its own. Throws Error naming `path` if it exists and cannot be removed.
void removeStaleFile(const std::string& path);

}  // namespace graspsim
