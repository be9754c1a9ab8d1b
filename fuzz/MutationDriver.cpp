// A seeded mutation driver for the fuzz targets where libFuzzer is not available: the same command line as
// libFuzzer's for what CI uses (`TARGET -runs=N -seed=S CORPUS...`, files or folders). Every seed input runs
// once as it is, then N mutants of them (bit flips, interesting bytes and numbers, deletions, duplications,
// splices of two seeds), all drawn from one generator seeded with S, so a run is reproducible: with
// FLEET_FUZZ_SHOW=1 each mutant's index is printed before it runs, and `-dump=K` writes mutant K to the file
// fuzz-input-K (to keep a failing input as a regression test) instead of running it.
#include <dirent.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>
#include <sstream>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size);

namespace
{
    void addInputs(const std::string &path, std::vector<std::string> &corpus)
    {
        struct stat st
        {
        };
        if (::stat(path.c_str(), &st) != 0)
        {
            std::fprintf(stderr, "fuzz: no such corpus file or folder: %s\n", path.c_str());
            std::exit(2);
        }
        if (S_ISDIR(st.st_mode))
        {
            DIR *dir = ::opendir(path.c_str());
            std::vector<std::string> names;
            while (const dirent *e = dir ? ::readdir(dir) : nullptr)
                if (e->d_name[0] != '.')
                    names.push_back(path + "/" + e->d_name);
            if (dir)
                ::closedir(dir);
            std::sort(names.begin(), names.end());  // the same order on every file system
            for (const std::string &name : names)
                addInputs(name, corpus);
            return;
        }
        std::ifstream in(path, std::ios::binary);
        corpus.emplace_back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }

    const std::vector<std::string> &tokens()
    {
        static const std::vector<std::string> all = {"0",
                                                     "-1",
                                                     "1e308",
                                                     "-1e308",
                                                     "1e-320",
                                                     "nan",
                                                     ".nan",
                                                     ".inf",
                                                     "-.inf",
                                                     "2147483648",
                                                     "99999999999999999999",
                                                     "[",
                                                     "]",
                                                     "{",
                                                     "}",
                                                     ":",
                                                     ", ",
                                                     "\n",
                                                     "\r\n",
                                                     "\t",
                                                     " ",
                                                     "#",
                                                     "- ",
                                                     "\"",
                                                     "'",
                                                     "!!str ",
                                                     "&a ",
                                                     "*a",
                                                     std::string(1, '\0'),
                                                     "\xff",
                                                     "@",
                                                     ".",
                                                     "type octile\n",
                                                     "map\n",
                                                     ";"};
        return all;
    }

    std::string mutate(std::string s, const std::vector<std::string> &corpus, std::mt19937_64 &rng)
    {
        auto below = [&](std::size_t n) { return n == 0 ? 0 : static_cast<std::size_t>(rng() % n); };
        const int rounds = 1 + static_cast<int>(below(4));
        for (int r = 0; r < rounds; ++r)
        {
            const std::size_t at = below(s.size() + 1);
            switch (below(7))
            {
                case 0:  // flip one bit
                    if (!s.empty())
                        s[below(s.size())] ^= static_cast<char>(1u << below(8));
                    break;
                case 1:  // one random byte
                    if (!s.empty())
                        s[below(s.size())] = static_cast<char>(below(256));
                    break;
                case 2:  // insert a token
                    s.insert(at, tokens()[below(tokens().size())]);
                    break;
                case 3:  // delete a range
                    s.erase(at, 1 + below(16));
                    break;
                case 4:  // duplicate a range
                    if (at < s.size())
                        s.insert(below(s.size() + 1), s.substr(at, 1 + below(64)));
                    break;
                case 5:  // replace a number by a token
                {
                    const std::size_t digit = s.find_first_of("0123456789", at);
                    if (digit != std::string::npos)
                    {
                        const std::size_t end = s.find_first_not_of("0123456789.e-+", digit);
                        s.replace(digit, (end == std::string::npos ? s.size() : end) - digit, tokens()[below(10)]);
                    }
                    break;
                }
                default:  // splice in a piece of another seed
                {
                    const std::string &other = corpus[below(corpus.size())];
                    const std::size_t from = below(other.size() + 1);
                    s.insert(at, other.substr(from, below(256)));
                    break;
                }
            }
        }
        return s;
    }
}  // namespace

int main(int argc, char **argv)
{
    long runs = 1000;
    unsigned long long seed = 1;
    long dump = -1;
    std::vector<std::string> corpus;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        if (arg.rfind("-runs=", 0) == 0)
            runs = std::strtol(arg.c_str() + 6, nullptr, 10);
        else if (arg.rfind("-dump=", 0) == 0)
            dump = std::strtol(arg.c_str() + 6, nullptr, 10);
        else if (arg.rfind("-seed=", 0) == 0)
            seed = std::strtoull(arg.c_str() + 6, nullptr, 10);
        else if (!arg.empty() && arg[0] == '-')
            continue;  // other libFuzzer flags do not apply to this driver
        else
            addInputs(arg, corpus);
    }
    if (corpus.empty())
        corpus.emplace_back();
    for (const std::string &input : corpus)
        if (dump < 0)
            LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(input.data()), input.size());
    std::mt19937_64 rng(seed);
    for (long i = 0; i < runs; ++i)
    {
        const std::string input = mutate(corpus[static_cast<std::size_t>(rng() % corpus.size())], corpus, rng);
        if (i == dump)
        {
            std::ofstream("fuzz-input-" + std::to_string(i), std::ios::binary) << input;
            return 0;
        }
        if (dump >= 0)
            continue;
        if (std::getenv("FLEET_FUZZ_SHOW"))
            std::fprintf(stderr, "run %ld: %zu bytes\n", i, input.size());
        LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t *>(input.data()), input.size());
    }
    std::printf("fuzz: %zu seed inputs and %ld mutants, every one a success or a located input error\n", corpus.size(),
                runs);
    return 0;
}
