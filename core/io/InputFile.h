#ifndef FLEET_CORE_IO_INPUTFILE_
#define FLEET_CORE_IO_INPUTFILE_

#include <cstddef>
#include <string>

namespace fleet
{
    /** \brief Largest input file any reader accepts, in bytes (256 MiB): above the largest accepted map (a
        MovingAI map or PGM image of kMaxMapCells cells with its line ends) and far above any scenario, log or
        Q-table fleet writes. */
    constexpr std::size_t kMaxInputBytes = 256u << 20;

    /** \brief The one way fleet opens an input file: \e path must name a regular file (a symlink to one is fine);
        a directory, FIFO, socket, character device (`/dev/zero`, a terminal) or block device is refused by name,
        and so is a file larger than \e maxBytes. The read itself is bounded by \e maxBytes too, so a file that
        grows while it is read (or a `/proc` file that reports size 0) cannot exhaust memory. \e what names the
        file's role in messages ("map file", "PGM image"). Every problem is an InputError located at \e path. */
    std::string readInputFile(const std::string &path, const std::string &what = "input file",
                              std::size_t maxBytes = kMaxInputBytes);

    /** \brief The checks of readInputFile() without the read: throws InputError unless \e path names a regular
        file of at most \e maxBytes bytes. For readers that hand the path to a library. */
    void checkInputFile(const std::string &path, const std::string &what = "input file",
                        std::size_t maxBytes = kMaxInputBytes);
}  // namespace fleet

#endif
