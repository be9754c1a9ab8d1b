#ifndef FLEET_BENCH_REPORT_TRACEWRITER_
#define FLEET_BENCH_REPORT_TRACEWRITER_

#include <fstream>
#include <string>

#include "core/Episode.h"

namespace fleet
{
    /** \brief Writes the per-step trace CSV of `fleet run --trace`, one row per robot per step, flushed as it
        goes so that a run that fails half-way keeps what it wrote. Columns (docs/run.md):
        step,time,robot,x,y,theta,v,omega,activity,task,mu_x,mu_y,mu_theta,P_xx,P_xy,P_xtheta,P_yy,P_ytheta,P_thetatheta,
        reverted
     */
    class TraceWriter
    {
    public:
        /** \brief Opens \e path for writing; throws InputError when it cannot. */
        explicit TraceWriter(const std::string &path);
        void write(const TraceRow &row);
        static const char *header();

    private:
        std::string path_;
        std::ofstream out_;
        long rows_{0};
    };
}  // namespace fleet

#endif
