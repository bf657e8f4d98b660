// The plant's rigid-body terms (cplant_rigid of runtime/simulation/compiled_plant.c: its frames,
// M and c + g) against Pinocchio's aba and crba + nonLinearEffects, per call, in one program
// (benchmarks/bench_plant.py --per-call writes the chain's parameters and runs it).
//
//     per_call PARAMETERS time            ns per call of each function, five alternating rounds
//     per_call PARAMETERS NAME REPS       NAME alone REPS times (for callgrind's instruction count)
//
// PARAMETERS: the joint count n, then per array (in this order) its doubles: origin 3n, rot 9n,
// axis 3n, motor 3n, tool 3, body 10n, gravity 3 (the plant's z-frames, compiled_plant.z_frames),
// then uorig 3n, urot 9n, uaxis 3n, ubody 10n (mass, com 3, xx yy zz xy xz yz) of the same chain
// as runtime.pinocchio_model builds it. The program checks that M and c + g agree with Pinocchio's.
#include <pinocchio/multibody.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <map>
#include <string>
#include <vector>
extern "C" {
#include "plant_layout.h"
void cplant_rigid(cplant_t *p, const double *q, const double *qd, double *M, double *nle);
int cplant_work_doubles(int n);
}

using namespace pinocchio;
using Array = std::vector<double>;

static Model build(int n, const Array &orig, const Array &rot, const Array &axis, const Array &body,
                   const Array &gravity, bool rz) {
    Model m;
    JointIndex parent = 0;
    for (int k = 0; k < n; ++k) {
        Eigen::Matrix3d R;
        for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = rot[9 * k + i];
        const SE3 placement(R, Eigen::Vector3d(orig[3 * k], orig[3 * k + 1], orig[3 * k + 2]));
        const std::string name = "j" + std::to_string(k);
        if (rz)
            parent = m.addJoint(parent, JointModelRZ(), placement, name);
        else
            parent = m.addJoint(parent, JointModelRevoluteUnaligned(axis[3 * k], axis[3 * k + 1], axis[3 * k + 2]),
                                placement, name);
        const double *b = body.data() + 10 * k;
        Eigen::Matrix3d I;
        I << b[4], b[7], b[8], b[7], b[5], b[9], b[8], b[9], b[6];
        m.appendBodyToJoint(parent, Inertia(b[0], Eigen::Vector3d(b[1], b[2], b[3]), I), SE3::Identity());
    }
    m.gravity.linear(Eigen::Vector3d(gravity[0], gravity[1], gravity[2]));
    return m;
}

int main(int argc, char **argv) {
    if (argc < 3) return 1;
    std::ifstream in(argv[1]);
    int n;
    in >> n;
    const char *keys[] = {"origin", "rot", "axis", "motor", "tool", "body", "gravity", "uorig", "urot", "uaxis", "ubody"};
    const int sizes[] = {3 * n, 9 * n, 3 * n, 3 * n, 3, 10 * n, 3, 3 * n, 9 * n, 3 * n, 10 * n};
    std::map<std::string, Array> a;
    for (int k = 0; k < 11; ++k) {
        Array v((size_t)sizes[k]);
        for (double &x : v) in >> x;
        a[keys[k]] = v;
    }
    if (!in) return 1;
    Model mu = build(n, a["uorig"], a["urot"], a["uaxis"], a["ubody"], a["gravity"], false);
    Model mz = build(n, a["origin"], a["rot"], a["axis"], a["body"], a["gravity"], true);
    Data du(mu), dz(mz);
    Array work((size_t)cplant_work_doubles(n));
    cplant_t p;
    std::memset(&p, 0, sizeof p);
    p.n = n;
    p.origin = a["origin"].data(); p.rot = a["rot"].data(); p.axis = a["axis"].data(); p.motor = a["motor"].data();
    p.tool = a["tool"].data(); p.body = a["body"].data(); p.gravity = a["gravity"].data(); p.work = work.data();
    const int S = 64;
    std::vector<Eigen::VectorXd> q(S), v(S), tau(S);
    std::srand(1);
    for (int s = 0; s < S; ++s) {
        q[s] = Eigen::VectorXd::Random(n) * 3;
        v[s] = Eigen::VectorXd::Random(n) * 2;
        tau[s] = Eigen::VectorXd::Random(n);
    }
    Array M((size_t)(n * n)), nle((size_t)n);
    double sink = 0;
    // the check: the plant's M and c + g are Pinocchio's
    cplant_rigid(&p, q[3].data(), v[3].data(), M.data(), nle.data());
    crba(mz, dz, q[3]);
    nonLinearEffects(mz, dz, q[3], v[3]);
    double err = 0, scale = 1;
    for (int i = 0; i < n; ++i) {
        err = std::max(err, std::abs(nle[i] - dz.nle[i]));
        for (int j = i; j < n; ++j) {
            err = std::max(err, std::abs(M[i * n + j] - dz.M(i, j)));
            scale = std::max(scale, std::abs(dz.M(i, j)));
        }
    }
    if (err > 1e-9 * scale) {
        std::printf("mismatch %g\n", err);
        return 2;
    }
    const std::vector<std::pair<std::string, std::function<void(int)>>> fns = {
        {"plant", [&](int s) { cplant_rigid(&p, q[s].data(), v[s].data(), M.data(), nle.data()); sink += M[0] + nle[0]; }},
        {"aba_unaligned", [&](int s) { aba(mu, du, q[s], v[s], tau[s]); sink += du.ddq[0]; }},
        {"aba_zframe", [&](int s) { aba(mz, dz, q[s], v[s], tau[s]); sink += dz.ddq[0]; }},
        {"crba_nle_zframe", [&](int s) { crba(mz, dz, q[s]); nonLinearEffects(mz, dz, q[s], v[s]); sink += dz.M(0, 0) + dz.nle[0]; }},
    };
    const std::string mode = argv[2];
    if (mode != "time") {
        const long reps = argc > 3 ? std::atol(argv[3]) : 1000;
        for (const auto &f : fns)
            if (f.first == mode)
                for (long r = 0; r < reps; ++r) f.second((int)(r % S));
        std::fprintf(stderr, "%g\n", sink);
        return 0;
    }
    const long reps = 20000;
    for (int round = 0; round < 5; ++round)
        for (const auto &f : fns) {
            const auto t0 = std::chrono::steady_clock::now();
            for (long r = 0; r < reps; ++r) f.second((int)(r % S));
            const auto t1 = std::chrono::steady_clock::now();
            std::printf("%d %s %.2f\n", round, f.first.c_str(), std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
        }
    std::fprintf(stderr, "%g\n", sink);
    return 0;
}
