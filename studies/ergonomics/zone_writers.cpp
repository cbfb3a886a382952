#include "studies/ergonomics/zone_writers.h"

#include <plplot.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <stdexcept>

#include "studies/common/plplot_page.h"

namespace dhsim::studies {
namespace {

void fillRect(double x0, double x1, double y0, double y1) {
  PLFLT x[4] = {x0, x1, x1, x0}, y[4] = {y0, y0, y1, y1};
  plfill(4, x, y);
}

}  // namespace

void writeZoneCsv(const ZoneResult& z, const std::string& path) {
  std::ofstream os(path);
  os << "x_m,y_m,z_m,reachable,residual_m";
  for (const std::string& m : z.measures) os << "," << m << "," << m << "_gray";
  os << "\n" << std::setprecision(10);
  for (size_t i = 0; i < z.points_G_m.size(); ++i) {
    const Eigen::Vector3d& p = z.points_G_m[i];
    os << p.x() << "," << p.y() << "," << p.z() << "," << int(z.reachable[i]) << ","
       << z.residual_m[i];
    for (size_t m = 0; m < z.measures.size(); ++m) {
      os << ",";
      if (std::isfinite(z.values[m][i])) os << z.values[m][i];
      os << "," << z.gray[m][i];
    }
    os << "\n";
  }
  if (!os) throw std::runtime_error("cannot write " + path);
}

void writeZoneVti(const ZoneResult& z, const std::string& path) {
  std::ofstream os(path);
  const int nx = z.resolution[0], ny = z.resolution[1], nz = z.resolution[2];
  auto spacing = [&](int a) { return z.spacing_m[a] > 0.0 ? z.spacing_m[a] : 1.0; };
  os << std::setprecision(10);
  os << "<?xml version=\"1.0\"?>\n"
     << "<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
     << "  <ImageData WholeExtent=\"0 " << nx - 1 << " 0 " << ny - 1 << " 0 " << nz - 1
     << "\" Origin=\"" << z.lower_G_m.x() << " " << z.lower_G_m.y() << " " << z.lower_G_m.z()
     << "\" Spacing=\"" << spacing(0) << " " << spacing(1) << " " << spacing(2) << "\">\n"
     << "    <Piece Extent=\"0 " << nx - 1 << " 0 " << ny - 1 << " 0 " << nz - 1 << "\">\n"
     << "      <PointData Scalars=\"reachable\">\n"
     << "        <DataArray type=\"UInt8\" Name=\"reachable\" format=\"ascii\">\n";
  for (unsigned char r : z.reachable) os << int(r) << " ";
  os << "\n        </DataArray>\n";
  for (size_t m = 0; m < z.measures.size(); ++m) {
    os << "        <DataArray type=\"Int16\" Name=\"" << z.measures[m]
       << "_gray\" format=\"ascii\">\n";
    for (int g : z.gray[m]) os << g << " ";
    os << "\n        </DataArray>\n";
    os << "        <DataArray type=\"Float64\" Name=\"" << z.measures[m]
       << "\" format=\"ascii\">\n";
    for (double v : z.values[m]) {
      if (std::isfinite(v))
        os << v << " ";
      else
        os << "nan ";
    }
    os << "\n        </DataArray>\n";
  }
  os << "      </PointData>\n    </Piece>\n  </ImageData>\n</VTKFile>\n";
  if (!os) throw std::runtime_error("cannot write " + path);
}

void plotZoneSlice(const ZoneResult& z, int m, int iz, const std::string& path_png,
                   const std::string& title) {
  const int nx = z.resolution[0], ny = z.resolution[1];
  const double dx = z.spacing_m.x() > 0.0 ? z.spacing_m.x() : 0.05;
  const double dy = z.spacing_m.y() > 0.0 ? z.spacing_m.y() : 0.05;
  const double x0 = z.lower_G_m.x() - 0.5 * dx, x1 = z.lower_G_m.x() + (nx - 0.5) * dx;
  const double y0 = z.lower_G_m.y() - 0.5 * dy, y1 = z.lower_G_m.y() + (ny - 0.5) * dy;

  drawPngAndSvg(path_png, 800, 640, "plotZoneSlice", [&] {
    plscol0(2, 220, 30, 30);
    plvpor(0.10, 0.78, 0.12, 0.90);
    plwind(x0, x1, y0, y1);
    for (int iy = 0; iy < ny; ++iy) {
      for (int ix = 0; ix < nx; ++ix) {
        const int i = z.index(ix, iy, iz);
        const int g = z.gray[m][i];
        if (g == kUnreachableGray) {
          plcol0(2);
        } else {
          plscol0(15, g, g, g);
          plcol0(15);
        }
        const Eigen::Vector3d& p = z.points_G_m[i];
        fillRect(p.x() - 0.5 * dx, p.x() + 0.5 * dx, p.y() - 0.5 * dy, p.y() + 0.5 * dy);
      }
    }
    plcol0(1);
    plbox("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    char heading[256];
    std::snprintf(heading, sizeof heading, "%s, z = %.3f m", title.c_str(),
                  z.lower_G_m.z() + iz * z.spacing_m.z());
    pllab("x (m, forward)", "y (m, left)", heading);
    // Colour bar: gray level 0 (best) to 255 (the worst reachable point); red: unreachable.
    plvpor(0.84, 0.88, 0.12, 0.90);
    plwind(0.0, 1.0, 0.0, 255.0);
    for (int k = 0; k < 64; ++k) {
      const int g = static_cast<int>(std::lround(255.0 * (k + 0.5) / 64.0));
      plscol0(15, g, g, g);
      plcol0(15);
      fillRect(0.0, 1.0, 255.0 * k / 64.0, 255.0 * (k + 1) / 64.0);
    }
    plcol0(1);
    plbox("bc", 0.0, 0, "bcmstv", 0.0, 0);
    plmtex("r", 4.5, 0.5, 0.5,
           (z.measures[m] + " gray level (255 worst; red: unreachable)").c_str());
  });
}

}  // namespace dhsim::studies
