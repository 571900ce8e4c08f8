// Samples a mesh with the installed library and checks the capacities.
#include <cstdio>

#include "mesh/mesh_loader.h"
#include "sampling/surface_sampling.h"

int main(int argc, char** argv) {
    const ccbn::LoadedMesh loaded = ccbn::load_mesh(argv[1]);
    ccbn::SampleRequest request;
    request.n = argc > 2 ? std::atoi(argv[2]) : 200;
    const ccbn::SampleResult result = ccbn::sample_surface(loaded.mesh, request);
    std::printf("%zu points, converged %d, capacity sum %.12g of %.12g\n", result.points.size(), int(result.converged),
                result.diagram.total_capacity(), ccbn::density_integral(loaded.mesh));
    return result.converged && result.points.size() == size_t(request.n) ? 0 : 1;
}
