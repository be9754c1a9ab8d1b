#include "bench/report/TraceWriter.h"

#include <cstdio>

#include "core/Error.h"

namespace fleet
{
    const char *TraceWriter::header()
    {
        return "step,time,robot,x,y,theta,v,omega,activity,task,mu_x,mu_y,mu_theta,"
               "P_xx,P_xy,P_xtheta,P_yy,P_ytheta,P_thetatheta,reverted";
    }

    TraceWriter::TraceWriter(const std::string &path) : path_(path), out_(path)
    {
        if (!out_)
            throw InputError(path, "cannot open the trace file for writing");
        out_ << header() << '\n';
    }

    void TraceWriter::write(const TraceRow &r)
    {
        char buf[512];
        const auto &mu = r.belief.mean;
        const auto &P = r.belief.covariance;
        std::snprintf(buf, sizeof buf,
                      "%d,%.3f,%d,%.6f,%.6f,%.6f,%.6f,%.6f,%s,%d,%.6f,%.6f,%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d\n",
                      r.step, r.time, r.robot, r.truth.x, r.truth.y, r.truth.theta, r.command.v, r.command.omega,
                      toString(r.activity), r.task, mu.x(), mu.y(), mu.z(), P(0, 0), P(0, 1), P(0, 2), P(1, 1), P(1, 2),
                      P(2, 2), r.reverted ? 1 : 0);
        out_ << buf;
        if (++rows_ % 256 == 0)
            out_.flush();
        if (!out_)
            throw InputError(path_, "writing the trace failed");
    }
}  // namespace fleet
