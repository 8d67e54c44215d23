// The Eigen row of the convention map (docs/CONVENTIONS.md, "Other
// libraries' conventions"), run against Eigen itself by
// scripts/peers/check_peers.py. One job per stdin line:
//
//   i j k  b0 b1 b2  m00 m01 m02 m10 m11 m12 m20 m21 m22
//
// (i, j, k: Eigen's axis indices, 0 = x; b: three angles; m: a row-major
// matrix). Prints one line: the nine row-major entries of
// AngleAxis(b0, e_i) * AngleAxis(b1, e_j) * AngleAxis(b2, e_k), then the
// three angles of m.eulerAngles(i, j, k). Nothing else: the checking is in
// Python, so this file holds only the calls the map names.
#include <Eigen/Geometry>
#include <cstdio>
#include <iostream>

int main() {
    std::fprintf(stderr, "Eigen %d.%d.%d\n", EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION,
                 EIGEN_MINOR_VERSION);
    int ax[3];
    double b[3];
    Eigen::Matrix3d m;
    while (std::cin >> ax[0] >> ax[1] >> ax[2] >> b[0] >> b[1] >> b[2]) {
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) std::cin >> m(r, c);
        if (!std::cin) return 1;
        const Eigen::Matrix3d built =
            (Eigen::AngleAxisd(b[0], Eigen::Vector3d::Unit(ax[0])) *
             Eigen::AngleAxisd(b[1], Eigen::Vector3d::Unit(ax[1])) *
             Eigen::AngleAxisd(b[2], Eigen::Vector3d::Unit(ax[2])))
                .toRotationMatrix();
        const Eigen::Vector3d ea = m.eulerAngles(ax[0], ax[1], ax[2]);
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 3; ++c) std::printf("%.17g ", built(r, c));
        std::printf("%.17g %.17g %.17g\n", ea[0], ea[1], ea[2]);
    }
    return 0;
}
