#include "kestrel/slam/surface_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace kestrel::slam {

bool fitSurface(const Eigen::Vector3f* nb, int count, Surface& out, double max_rms) {
    if (count < 3) return false;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (int i = 0; i < count; ++i)
        mean += nb[i].cast<double>();
    mean /= count;
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (int i = 0; i < count; ++i) {
        const Eigen::Vector3d d = nb[i].cast<double>() - mean;
        cov += d * d.transpose();
    }
    cov /= count;
    out.mean = mean;
    if (cov(2, 2) < 1e-6) {  // all at one height (2D scans): fit a line in x-y
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
        es.computeDirect(cov.topLeftCorner<2, 2>());
        const Eigen::Vector2d n = es.eigenvectors().col(0);
        if (es.eigenvalues()(1) < 1e-8) return false;
        if (!(es.eigenvalues()(0) <= max_rms * max_rms)) return false;
        out.n = Eigen::Vector3d(n.x(), n.y(), 0.0);
        return true;
    }
    // Closed-form 3×3 eigen decomposition: ~5× faster than the iterative solver and accurate to
    // well below the scanner's noise for these covariances (metres²).
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
    es.computeDirect(cov);
    const Eigen::Vector3d lambda = es.eigenvalues();  // ascending
    if (lambda(1) < 0.05 * lambda(2)) {
        // A line, not a plane: one scan layer of a wall seen with a little tilt and noise (a
        // hovering vehicle's map). The plane normal is then ill-defined — the smallest
        // eigenvector may point anywhere around the line — so use the vertical plane through
        // the line, as in the 2D case. A near-vertical line (a pole seen at several heights)
        // constrains nothing horizontal: skip it.
        const Eigen::Vector3d d = es.eigenvectors().col(2);
        const Eigen::Vector3d n(-d.y(), d.x(), 0.0);
        if (n.norm() < 0.5) return false;
        out.n = n.normalized();
        // The spread about that vertical plane: nᵀ·cov·n.
        if (!(out.n.dot(cov * out.n) <= max_rms * max_rms)) return false;
        return true;
    }
    if (!(lambda(0) <= max_rms * max_rms)) return false;
    out.n = es.eigenvectors().col(0);
    return out.n.head<2>().norm() >= 0.2;
}

}  // namespace kestrel::slam
