#ifndef FLEET_BENCH_CLI_INTERRUPT_
#define FLEET_BENCH_CLI_INTERRUPT_

namespace fleet
{
    namespace cli
    {
        /** \brief While it exists, SIGINT and SIGTERM do not end the process: the first one is recorded, so that a
            command running many runs stops at the next run boundary and writes what it has (a valid log that
            says how many runs it holds). The handler is one-shot (SA_RESETHAND): a second signal of the same
            kind ends the process as it would have without the guard. The destructor restores the previous
            handlers. One guard at a time. */
        class InterruptGuard
        {
        public:
            InterruptGuard();
            ~InterruptGuard();
            InterruptGuard(const InterruptGuard &) = delete;
            InterruptGuard &operator=(const InterruptGuard &) = delete;

            /** \brief The signal received (SIGINT or SIGTERM), 0 while none has been. */
            int signal() const;
            /** \brief "SIGINT", "SIGTERM" or "" */
            const char *signalName() const;
        };
    }  // namespace cli
}  // namespace fleet

#endif
