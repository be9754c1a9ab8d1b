#include "bench/cli/Interrupt.h"

#include <csignal>
#include <stdexcept>

namespace fleet
{
    namespace cli
    {
        namespace
        {
            volatile std::sig_atomic_t received = 0;
            bool active = false;
            struct sigaction previousInt, previousTerm;

            extern "C" void recordSignal(int sig)
            {
                received = sig;
            }
        }  // namespace

        InterruptGuard::InterruptGuard()
        {
            if (active)
                throw std::logic_error("InterruptGuard: one guard at a time");
            active = true;
            received = 0;
            struct sigaction action = {};
            action.sa_handler = recordSignal;
            sigemptyset(&action.sa_mask);
            action.sa_flags = SA_RESETHAND | SA_RESTART;
            sigaction(SIGINT, &action, &previousInt);
            sigaction(SIGTERM, &action, &previousTerm);
        }

        InterruptGuard::~InterruptGuard()
        {
            sigaction(SIGINT, &previousInt, nullptr);
            sigaction(SIGTERM, &previousTerm, nullptr);
            active = false;
        }

        int InterruptGuard::signal() const
        {
            return received;
        }

        const char *InterruptGuard::signalName() const
        {
            return received == SIGINT ? "SIGINT" : received == SIGTERM ? "SIGTERM" : "";
        }
    }  // namespace cli
}  // namespace fleet
