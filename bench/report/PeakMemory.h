#ifndef FLEET_BENCH_REPORT_PEAKMEMORY_
#define FLEET_BENCH_REPORT_PEAKMEMORY_

namespace fleet
{
    /** \brief The process's peak resident set size per run. Linux keeps a high-water mark of the resident set
        (VmHWM in /proc/self/status); writing 5 to /proc/self/clear_refs resets it to the current resident set.
        reset() before a run and peakMb() after it give the run's peak: the whole process's resident memory at
        its highest during the run (the memory the process held before the run included). Where the reset is
        refused, peakMb() is the high-water mark since the process started (getrusage's ru_maxrss), and
        resetWorked() says so, so that the log records which one it holds. */
    class PeakMemory
    {
    public:
        /** \brief Resets the high-water mark; returns whether the kernel accepted it. */
        bool reset();
        /** \brief Whether the last reset() was accepted. */
        bool resetWorked() const
        {
            return reset_;
        }
        /** \brief The high-water mark in MB (VmHWM, else ru_maxrss). */
        double peakMb() const;

    private:
        bool reset_{false};
    };
}  // namespace fleet

#endif
