// One request, start to finish, on a worker: check every field, get the
// object (mesh cache or inline arrays), plan with the public C API, and fill
// the response. Every problem becomes a status and a message.
#pragma once

#include <atomic>
#include <string>

#include "config.h"
#include "mesh_cache.h"
#include "request.h"
#include "response.h"

namespace fcgd {

struct PlanContext {
    const Config *config;
    MeshCache *meshes;
    std::string daemon_id;
    // Once true, a running search stops where it is and is answered with
    // what it found (complete = false): the end of the shutdown grace.
    const std::atomic<bool> *cut_searches = nullptr;
};

Response plan_request(const Request &req, const PlanContext &ctx);

}  // namespace fcgd
