#include "kestrel/sim/mesh_loader.h"

#include <Eigen/Geometry>

#include <vtkAlgorithm.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkIdList.h>
#include <vtkOBJReader.h>
#include <vtkPLYReader.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSTLReader.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

namespace kestrel::sim {

namespace {

// VTK prints reader errors to its output window unless someone observes them; we observe them and
// keep the first message, so a bad file gives one precise error and nothing on stderr.
void captureMessage(vtkObject*, unsigned long, void* client, void* call) {
    auto* message = static_cast<std::string*>(client);
    if (message->empty() && call != nullptr) *message = static_cast<const char*>(call);
}

std::string lowerExtension(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

void appendTriangle(TriangleSoup& soup, vtkPoints* points, vtkIdType a, vtkIdType b, vtkIdType c) {
    double pa[3], pb[3], pc[3];
    points->GetPoint(a, pa);
    points->GetPoint(b, pb);
    points->GetPoint(c, pc);
    const Eigen::Vector3d va(pa[0], pa[1], pa[2]), vb(pb[0], pb[1], pb[2]), vc(pc[0], pc[1], pc[2]);
    if ((vb - va).cross(vc - va).norm() < 1e-12) return;  // degenerate
    soup.vertices.push_back(va);
    soup.vertices.push_back(vb);
    soup.vertices.push_back(vc);
}

std::string trimmed(std::string s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())))
        s.pop_back();
    return s;
}

}  // namespace

std::optional<TriangleSoup> loadTriangleMesh(const std::string& path, std::string* error) {
    auto fail = [&](const std::string& reason) -> std::optional<TriangleSoup> {
        if (error) *error = reason;
        return std::nullopt;
    };
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec))
        return fail("mesh file '" + path + "' not found");
    if (!std::ifstream(path, std::ios::binary).good()) return fail("cannot open '" + path + "'");

    const std::string ext = lowerExtension(path);
    vtkSmartPointer<vtkAlgorithm> reader;
    if (ext == ".ply") {
        auto r = vtkSmartPointer<vtkPLYReader>::New();
        r->SetFileName(path.c_str());
        reader = r;
    } else if (ext == ".obj") {
        auto r = vtkSmartPointer<vtkOBJReader>::New();
        r->SetFileName(path.c_str());
        reader = r;
    } else if (ext == ".stl") {
        auto r = vtkSmartPointer<vtkSTLReader>::New();
        r->SetFileName(path.c_str());
        reader = r;
    } else {
        return fail("unsupported mesh format '" + ext + "' (use .ply, .obj or .stl)");
    }
    std::string message;
    auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
    observer->SetCallback(captureMessage);
    observer->SetClientData(&message);
    reader->AddObserver(vtkCommand::ErrorEvent, observer);
    reader->AddObserver(vtkCommand::WarningEvent, observer);
    reader->Update();
    auto* data = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
    if (!message.empty() || reader->GetErrorCode() != 0 || data == nullptr) {
        return fail("cannot read '" + path + "'" +
                    (message.empty() ? std::string() : ": " + trimmed(message)));
    }

    TriangleSoup soup;
    vtkPoints* points = data->GetPoints();
    if (points != nullptr) {
        auto ids = vtkSmartPointer<vtkIdList>::New();
        vtkCellArray* polys = data->GetPolys();
        for (vtkIdType cell = 0; polys != nullptr && cell < polys->GetNumberOfCells(); ++cell) {
            polys->GetCellAtId(cell, ids);
            for (vtkIdType k = 1; k + 1 < ids->GetNumberOfIds(); ++k)
                appendTriangle(soup, points, ids->GetId(0), ids->GetId(k), ids->GetId(k + 1));
        }
        vtkCellArray* strips = data->GetStrips();
        for (vtkIdType cell = 0; strips != nullptr && cell < strips->GetNumberOfCells(); ++cell) {
            strips->GetCellAtId(cell, ids);
            for (vtkIdType k = 0; k + 2 < ids->GetNumberOfIds(); ++k)
                appendTriangle(soup, points, ids->GetId(k), ids->GetId(k + 1), ids->GetId(k + 2));
        }
    }
    if (soup.vertices.empty()) return fail("'" + path + "' holds no triangles");
    return soup;
}

}  // namespace kestrel::sim
