#include "core/io/InputFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/Error.h"

namespace fleet
{
    namespace
    {
        std::string kindOf(mode_t mode)
        {
            if (S_ISDIR(mode))
                return "a directory";
            if (S_ISFIFO(mode))
                return "a FIFO";
            if (S_ISSOCK(mode))
                return "a socket";
            if (S_ISCHR(mode))
                return "a character device";
            if (S_ISBLK(mode))
                return "a block device";
            return "a special file";
        }

        std::string tooLarge(const std::string &what, std::size_t maxBytes)
        {
            return what + " is larger than the limit of " + std::to_string(maxBytes) + " bytes";
        }

        /** Closes the descriptor on every path out. */
        struct Descriptor
        {
            int fd;
            ~Descriptor()
            {
                if (fd >= 0)
                    ::close(fd);
            }
        };

        /** Opens \e path without blocking (a FIFO with no writer would block a plain open) and checks that it is a
            regular file of at most \e maxBytes bytes; fstat on the open descriptor, so the checked file is the
            one read. */
        int openChecked(const std::string &path, const std::string &what, std::size_t maxBytes)
        {
            if (path.empty())
                throw InputError(what, "no file named (empty path)");
            const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
            if (fd < 0)
                throw InputError(path, "cannot open " + what + ": " + std::strerror(errno));
            Descriptor guard{fd};
            struct stat st
            {
            };
            if (::fstat(fd, &st) != 0)
                throw InputError(path, "cannot read " + what + ": " + std::strerror(errno));
            if (!S_ISREG(st.st_mode))
                throw InputError(path, "cannot read " + what + ": " + kindOf(st.st_mode) + ", not a regular file");
            if (static_cast<unsigned long long>(st.st_size) > maxBytes)
                throw InputError(path, tooLarge(what, maxBytes) + " (" + std::to_string(st.st_size) + " bytes)");
            guard.fd = -1;
            return fd;
        }
    }  // namespace

    void checkInputFile(const std::string &path, const std::string &what, std::size_t maxBytes)
    {
        Descriptor fd{openChecked(path, what, maxBytes)};
    }

    std::string readInputFile(const std::string &path, const std::string &what, std::size_t maxBytes)
    {
        Descriptor fd{openChecked(path, what, maxBytes)};
        std::string bytes;
        char buffer[1 << 16];
        while (true)
        {
            const ssize_t n = ::read(fd.fd, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR)
                continue;
            if (n < 0)
                throw InputError(path, "cannot read " + what + ": " + std::strerror(errno));
            if (n == 0)
                break;
            if (bytes.size() + static_cast<std::size_t>(n) > maxBytes)
                throw InputError(path, tooLarge(what, maxBytes));
            bytes.append(buffer, static_cast<std::size_t>(n));
        }
        return bytes;
    }
}  // namespace fleet
