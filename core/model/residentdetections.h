#pragma once
// One resident's detections as region indices: what the last-known-location and the learned
// behaviour both read from a day's detections.

#include "model/error.h"
#include "model/floor.h"
#include "model/home.h"

#include <string>
#include <vector>

namespace musb {

/// residentId's detections among seen, in their order, as {time, region index} records of type
/// Record; InputError for a region the floor does not have.
template <class Record>
std::vector<Record> residentDetections(const std::string &residentId, const std::vector<Detection> &seen,
                                       const Floor &floor)
{
    std::vector<Record> records;
    for (const Detection &d : seen) {
        if (d.resident != residentId)
            continue;
        const RegionIndex r = floor.indexOf(d.region);
        if (r < 0)
            throw InputError(d.region, "detection of " + residentId + " in an unknown region: " + d.region);
        records.push_back({d.time, r});
    }
    return records;
}

} // namespace musb
