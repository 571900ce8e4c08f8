#pragma once
// The files one command writes, checked before any work and put in place
// together at the end:
//  - add() refuses, before anything runs, an output that is a directory, whose
//    folder is missing or not writable, that is one of the command's inputs,
//    or that another option names too;
//  - write() puts the bytes in a temporary file beside the target (removed
//    if the process is interrupted), or in memory for a device or a FIFO;
//  - commit() renames every temporary file into place, and writes devices
//    and FIFOs in place (never replacing them with a regular file); a symlink
//    has its target written;
//  - without commit(), nothing is left: no temporary file, no folder made.
#include <functional>
#include <ostream>
#include <string>
#include <sys/types.h>
#include <vector>

namespace ccbn {

class OutputFiles {
public:
    OutputFiles() = default;
    ~OutputFiles();
    OutputFiles(const OutputFiles&) = delete;
    OutputFiles& operator=(const OutputFiles&) = delete;

    /// A file the command reads, which no output may replace.
    void add_input(const std::string& path);
    /// A file the command writes, named by `option` in messages ("-o").
    /// \throw OutputError naming the path, the option and the reason.
    void add(const std::string& path, const std::string& option);
    /// A folder files are written into; it (and missing parents) is made at
    /// the first write into it. \throw OutputError if it is a file.
    void add_folder(const std::string& path, const std::string& option);

    /// \pre `path` was added. \throw OutputError (disk full, ...), or what
    /// `fill` throws; that file's temporary is removed.
    void write(const std::string& path, const std::function<void(std::ostream&)>& fill);
    /// \throw OutputError naming the file that could not be put in place.
    void commit();

private:
    struct Identity {
        std::string canonical;  ///< absolute, symlinks resolved
        bool exists = false;
        dev_t device = 0;
        ino_t inode = 0;
        bool operator==(const Identity& other) const;
    };
    struct Output {
        std::string path, option;
        Identity target;
        bool in_place = false;  ///< a device or FIFO: written at commit, not renamed
        std::string temporary;  ///< set once written (regular targets)
        std::string bytes;      ///< in_place targets
        bool written = false;
    };
    static Identity identify(const std::string& path);
    Output& find(const std::string& path);
    bool in_planned_folder(const std::string& folder) const;
    void make_planned_folders();
    void roll_back();

    std::vector<Identity> inputs_;
    std::vector<Output> outputs_;
    std::vector<std::string> planned_folders_;  ///< to make, parents first
    std::vector<std::string> made_folders_;
    bool committed_ = false;
};

/// One file through OutputFiles: checked, written, put in place.
/// \throw OutputError naming `path`.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& fill);

}  // namespace ccbn
