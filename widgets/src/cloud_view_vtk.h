// Internal: CloudView's VTK objects (cloud_view.h), shared by its translation units
// (cloud_view*.cpp) and kept out of the public header so that no includer compiles VTK.
// CloudView::Vtk's constructor builds the scene's fixed part — the render window answering to the
// widget's Qt context, the colour tables, the overlay layers' looks, the eye-dome lighting pass;
// the widget's members fill and restyle it as the owner calls them.
// Units: metres, world frame (x forward at take-off, y left, z up). GUI thread only. GL resources
// are made in initializeGL() and paintGL() and released by releaseGL() (clearPoints() for the
// chunks it drops), always with the widget's context current.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <vector>

#include <vtkActor.h>
#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkEDLShading.h>
#include <vtkFloatArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkOpenGLPolyDataMapper.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderStepsPass.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include "kestrel/widgets/cloud_view.h"

namespace kestrel::widgets {

namespace detail {

// One drawable: a polydata with its mapper and actor.
struct Layer {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkPolyData> data;
    vtkNew<vtkPolyDataMapper> mapper;
    vtkNew<vtkActor> actor;

    Layer() {
        points->SetDataTypeToFloat();
        data->SetPoints(points);
        data->SetVerts(verts);
        data->SetLines(lines);
        mapper->SetInputData(data);
        mapper->ScalarVisibilityOff();
        actor->SetMapper(mapper);
    }
    void clear() {
        points->Reset();
        verts->Reset();
        lines->Reset();
        modified();
    }
    void modified() {
        points->Modified();
        verts->Modified();
        lines->Modified();
        data->Modified();
    }
    vtkIdType add(const Eigen::Vector3d& p) { return points->InsertNextPoint(p.data()); }
    void addVertex(const Eigen::Vector3d& p) {
        const vtkIdType id = add(p);
        verts->InsertNextCell(1, &id);
    }
    void addLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
        const vtkIdType ids[2] = {add(a), add(b)};
        lines->InsertNextCell(2, ids);
    }
};

// A polydata mapper that draws only the first `limit` indices of its point primitives: the
// cloud's chunks list their points in LOD class order (cloud_lod.h), so a prefix is a uniform
// subsample and the level of detail costs neither a second buffer nor a re-upload. The index
// buffer's count is narrowed just for the draw call and restored, so VTK's own bookkeeping
// (rebuilds, bounds, selection) still sees every point.
// VTK's type macros end without a semicolon, which clang-format misreads.
// clang-format off
class PrefixMapper : public vtkOpenGLPolyDataMapper {
  public:
    static PrefixMapper* New();
    vtkTypeMacro(PrefixMapper, vtkOpenGLPolyDataMapper)
    std::size_t limit = std::numeric_limits<std::size_t>::max();
    std::size_t uploads = 0;  // how often VTK (re)built this mapper's buffers

  protected:
    PrefixMapper() = default;
    ~PrefixMapper() override = default;
    void BuildBufferObjects(vtkRenderer* ren, vtkActor* act) override;
    void RenderPieceDraw(vtkRenderer* ren, vtkActor* act) override;
};
// clang-format on

// Up to kLodChunkPoints of the cloud: its own arrays, buffers and actor. Only the last chunk
// grows, so an append re-uploads at most one chunk.
struct Chunk {
    vtkNew<vtkPoints> points;
    vtkNew<vtkFloatArray> heights;        // colour scalars: z, m
    vtkNew<vtkFloatArray> doses;          // µSv/h, NaN = no sample within reach
    vtkNew<vtkUnsignedCharArray> labels;  // Label mode's palette index
    vtkNew<vtkCellArray> verts;           // one vertex per point, in LOD class order
    vtkNew<vtkPolyData> data;
    vtkNew<PrefixMapper> mapper;
    vtkNew<vtkActor> actor;

    // The chunk's actor shares `shared` (flat colour and point size follow the view's); its
    // mapper starts on `lut`, the height table.
    Chunk(vtkProperty* shared, vtkLookupTable* lut);
    std::size_t size() const { return static_cast<std::size_t>(points->GetNumberOfPoints()); }
    const float* xyz() const { return static_cast<const float*>(points->GetVoidPointer(0)); }
    // The vertex cells in class order, for the current size.
    void rebuildVerts();
};

}  // namespace detail

struct CloudView::Vtk {
    // `view` answers VTK's questions about its GL context; it must outlive this.
    explicit Vtk(CloudView* view);

    vtkNew<vtkGenericOpenGLRenderWindow> window;
    vtkNew<vtkRenderer> renderer;
    vtkNew<vtkRenderStepsPass> basic_pass;
    vtkNew<vtkEDLShading> edl_pass;
    vtkNew<vtkLookupTable> lut;
    vtkNew<vtkLookupTable> dose_lut;
    vtkNew<vtkLookupTable> label_lut;    // one entry per palette class, range (-0.5, n - 0.5)
    vtkNew<vtkFloatArray> path_doses;    // the path's vertices: µSv/h, NaN = none within reach
    vtkNew<vtkProperty> cloud_property;  // shared by every chunk's actor
    std::vector<std::unique_ptr<detail::Chunk>> chunks;
    detail::Layer scan, vehicle, path, picks, route, ellipsoids;
    vtkNew<vtkCallbackCommand> make_current, is_current, supports_gl, is_direct;
    bool gl_ready = false;
    bool edl_attached = false;

    std::vector<std::size_t> chunkSizes() const {
        std::vector<std::size_t> out;
        out.reserve(chunks.size());
        for (const auto& c : chunks)
            out.push_back(c->size());
        return out;
    }
};

}  // namespace kestrel::widgets
