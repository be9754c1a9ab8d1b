#include "allocation/Allocator.h"

#include "allocation/CbbaAllocator.h"
#include "allocation/ExactAllocator.h"
#include "allocation/NearestAllocator.h"
#include "allocation/RatioAllocator.h"
#include "allocation/ScobaAllocator.h"
#include "core/Error.h"

namespace fleet
{
    namespace allocation
    {
        std::vector<std::string> allocatorNames()
        {
            return {"scoba", "ratio", "nearest", "cbba", "exact"};
        }

        std::unique_ptr<Allocator> makeAllocator(const std::string &name)
        {
            if (name == "scoba")
                return std::make_unique<ScobaAllocator>();
            if (name == "ratio")
                return std::make_unique<RatioAllocator>();
            if (name == "nearest")
                return std::make_unique<NearestAllocator>();
            if (name == "cbba")
                return std::make_unique<CbbaAllocator>();
            if (name == "exact")
                return std::make_unique<ExactAllocator>();
            throw InputError("--solver", "unknown solver '" + name + "' (scoba, ratio, nearest, cbba, exact)");
        }
    }  // namespace allocation
}  // namespace fleet
