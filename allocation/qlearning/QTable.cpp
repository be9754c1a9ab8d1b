#include "allocation/qlearning/QTable.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "core/Error.h"
#include "core/io/InputFile.h"

namespace fleet
{
    namespace qlearning
    {
        namespace
        {
            constexpr const char *kMagic = "fleet-qtable";
            constexpr int kVersion = 1;

            std::string exact(double v)
            {
                char buf[40];
                std::snprintf(buf, sizeof buf, "%.17g", v);
                return buf;
            }

            std::string joined(const std::vector<double> &v)
            {
                std::string s;
                for (double x : v)
                    s += " " + exact(x);
                return s;
            }

            /** Reads the file line by line, skipping blank and comment lines, and names the line in errors. */
            class LineReader
            {
            public:
                explicit LineReader(const std::string &path) : path_(path), in_(readInputFile(path, "Q-table file"))
                {
                }

                /** The next record split into words; false at the end of the file. */
                bool next(std::vector<std::string> &words)
                {
                    std::string line;
                    while (std::getline(in_, line))
                    {
                        ++line_;
                        const auto first = line.find_first_not_of(" \t\r");
                        if (first == std::string::npos || line[first] == '#')
                            continue;
                        std::istringstream ss(line);
                        words.clear();
                        for (std::string w; ss >> w;)
                            words.push_back(w);
                        return true;
                    }
                    return false;
                }
                std::vector<std::string> expect(const std::string &what)
                {
                    std::vector<std::string> words;
                    if (!next(words))
                        throw InputError(path_ + ":" + std::to_string(line_), "file ends before " + what);
                    return words;
                }
                [[noreturn]] void fail(const std::string &what) const
                {
                    throw InputError(path_ + ":" + std::to_string(line_), what);
                }
                double number(const std::string &w) const
                {
                    errno = 0;
                    char *end = nullptr;
                    const double v = std::strtod(w.c_str(), &end);
                    if (end == w.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
                        fail("'" + w + "' is not a finite number");
                    return v;
                }
                long long integer(const std::string &w, long long lo, long long hi) const
                {
                    errno = 0;
                    char *end = nullptr;
                    const long long v = std::strtoll(w.c_str(), &end, 10);
                    if (end == w.c_str() || *end != '\0' || errno == ERANGE)
                        fail("'" + w + "' is not an integer");
                    if (v < lo || v > hi)
                        fail(std::to_string(v) + " is outside " + std::to_string(lo) + ".." + std::to_string(hi));
                    return v;
                }
                std::string where() const
                {
                    return path_ + ":" + std::to_string(line_);
                }

            private:
                std::string path_;
                std::istringstream in_;
                int line_{0};
            };

            /** "encoding top_k K zones X Y travel t... slack t... utility t..." */
            DispatchEncoding parseEncoding(LineReader &r, const std::vector<std::string> &w)
            {
                if (w.empty() || w[0] != "encoding")
                    r.fail("expected the 'encoding' line");
                DispatchEncoding e;
                e.travelThresholds.clear();
                e.slackThresholds.clear();
                e.utilityThresholds.clear();
                std::vector<double> *list = nullptr;
                bool haveK = false, haveZones = false;
                for (std::size_t k = 1; k < w.size(); ++k)
                {
                    if (w[k] == "top_k" && k + 1 < w.size())
                    {
                        e.topK = static_cast<int>(r.integer(w[++k], 1, 8));
                        haveK = true;
                        list = nullptr;
                    }
                    else if (w[k] == "zones" && k + 2 < w.size())
                    {
                        e.zonesX = static_cast<int>(r.integer(w[++k], 1, 64));
                        e.zonesY = static_cast<int>(r.integer(w[++k], 1, 64));
                        haveZones = true;
                        list = nullptr;
                    }
                    else if (w[k] == "travel")
                        list = &e.travelThresholds;
                    else if (w[k] == "slack")
                        list = &e.slackThresholds;
                    else if (w[k] == "utility")
                        list = &e.utilityThresholds;
                    else if (list)
                        list->push_back(r.number(w[k]));
                    else
                        r.fail("unexpected '" + w[k] + "' in the encoding line");
                }
                if (!haveK || !haveZones)
                    r.fail("the encoding line needs 'top_k K' and 'zones X Y'");
                e.validate(r.where());
                return e;
            }
        }  // namespace

        QTable::QTable(const DispatchEncoding &encoding)
            : encoding_(encoding)
            , actions_(encoding.actionCount())
            , q_(static_cast<std::size_t>(encoding.stateCount()) * static_cast<std::size_t>(actions_), 0.0)
            , visits_(static_cast<std::size_t>(encoding.stateCount()), 0)
        {
        }

        std::int64_t QTable::visitedStates() const
        {
            std::int64_t n = 0;
            for (std::uint64_t v : visits_)
                n += v > 0 ? 1 : 0;
            return n;
        }

        bool QTable::stored(std::int64_t s) const
        {
            if (visits(s) > 0)
                return true;
            for (int a = 0; a < actions_; ++a)
                if (value(s, a) != 0.0)
                    return true;
            return false;
        }

        double QTable::maxValue(std::int64_t s) const
        {
            double best = value(s, encoding_.waitAction());
            for (int a = 0; a < encoding_.waitAction(); ++a)
                if (actionValid(encoding_, s, a) && value(s, a) > best)
                    best = value(s, a);
            return best;
        }

        int QTable::greedyAction(std::int64_t s) const
        {
            int best = encoding_.waitAction();
            for (int a = encoding_.waitAction() - 1; a >= 0; --a)  // downwards, so ties end on the lowest index
                if (actionValid(encoding_, s, a) && value(s, a) >= value(s, best))
                    best = a;
            return best;
        }

        void QTable::save(const std::string &path) const
        {
            std::ofstream out(path);
            if (!out)
                throw InputError(path, "cannot open the Q-table file for writing");
            write(out);
            out.flush();
            if (!out)
                throw InputError(path, "writing the Q-table failed");
        }

        void QTable::write(std::ostream &out) const
        {
            const DispatchEncoding &e = encoding_;
            out << "# fleet Q-learning dispatch table (docs/rl.md). State = zone + top-" << e.topK
                << " open tasks by travel time,\n"
                << "# each slot 0 = empty or 1 + (travel bucket * " << e.slackBuckets() << " + slack bucket) * "
                << e.utilityBuckets() << " + utility bucket; state = zone * " << e.slotCodes() << "^" << e.topK
                << " + sum slot_k * " << e.slotCodes() << "^k.\n"
                << "# Actions 0.." << e.topK - 1 << " = the task in that slot, " << e.waitAction()
                << " = wait. Rows: state visits Q(s,0) .. Q(s," << e.waitAction() << ").\n";
            out << kMagic << ' ' << kVersion << '\n';
            out << "encoding top_k " << e.topK << " zones " << e.zonesX << ' ' << e.zonesY << " travel"
                << joined(e.travelThresholds) << " slack" << joined(e.slackThresholds) << " utility"
                << joined(e.utilityThresholds) << '\n';
            for (const auto &kv : training_)
                out << "training " << kv.first << ' ' << kv.second << '\n';
            std::int64_t entries = 0;
            for (std::int64_t s = 0; s < e.stateCount(); ++s)
                entries += stored(s) ? 1 : 0;
            out << "entries " << entries << '\n';
            for (std::int64_t s = 0; s < e.stateCount(); ++s)
            {
                if (!stored(s))
                    continue;
                out << s << ' ' << visits(s);
                for (int a = 0; a < actions_; ++a)
                    out << ' ' << exact(value(s, a));
                out << '\n';
            }
            out << "end\n";
        }

        QTable QTable::load(const std::string &path)
        {
            LineReader r(path);
            std::vector<std::string> w = r.expect("the 'fleet-qtable 1' header");
            if (w.size() != 2 || w[0] != kMagic)
                r.fail("not a fleet Q-table: expected 'fleet-qtable 1'");
            if (r.integer(w[1], 0, 1000000) != kVersion)
                r.fail("unsupported Q-table version " + w[1] + " (this fleet reads version 1)");
            QTable table(parseEncoding(r, r.expect("the 'encoding' line")));
            w = r.expect("the 'entries' line");
            for (; !w.empty() && w[0] == "training"; w = r.expect("the 'entries' line"))
            {
                if (w.size() < 3)
                    r.fail("a training line is 'training KEY VALUE'");
                std::string value = w[2];
                for (std::size_t k = 3; k < w.size(); ++k)
                    value += ' ' + w[k];
                table.training_[w[1]] = value;
            }
            if (w.size() != 2 || w[0] != "entries")
                r.fail("expected 'entries N'");
            const long long n = r.integer(w[1], 0, table.encoding_.stateCount());
            std::int64_t previous = -1;
            for (long long row = 0; row < n; ++row)
            {
                w = r.expect("entry " + std::to_string(row + 1) + " of " + std::to_string(n));
                if (w.size() != static_cast<std::size_t>(table.actions_) + 2)
                    r.fail("an entry is 'state visits' and " + std::to_string(table.actions_) + " values, got " +
                           std::to_string(w.size()) + " words");
                const std::int64_t s = r.integer(w[0], 0, table.encoding_.stateCount() - 1);
                if (s <= previous)
                    r.fail("states must be listed in strictly ascending order");
                previous = s;
                const long long visits = r.integer(w[1], 0, std::numeric_limits<long long>::max());
                table.visits_[static_cast<std::size_t>(s)] = static_cast<std::uint64_t>(visits);
                for (int a = 0; a < table.actions_; ++a)
                    table.setValue(s, a, r.number(w[static_cast<std::size_t>(a) + 2]));
            }
            w = r.expect("the closing 'end'");
            if (w.size() != 1 || w[0] != "end")
                r.fail("expected 'end' after " + std::to_string(n) + " entries");
            if (r.next(w))
                r.fail("unexpected content after 'end'");
            return table;
        }
    }  // namespace qlearning
}  // namespace fleet
