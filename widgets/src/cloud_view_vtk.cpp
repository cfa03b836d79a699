// CloudView's VTK objects (cloud_view_vtk.h): the prefix-drawing mapper, a cloud chunk's arrays,
// and the scene's fixed part — the render window bound to the widget's Qt context, the height and
// dose colour tables, the overlays' colours and sizes.
#include "cloud_view_vtk.h"

#include <QOpenGLContext>
#include <algorithm>
#include <cstdint>

#include <vtkIdTypeArray.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLHelper.h>
#include <vtkOpenGLIndexBufferObject.h>
#include <vtkPointData.h>

#include "kestrel/widgets/height_colour_ramp.h"

namespace kestrel::widgets {

namespace detail {

PrefixMapper* PrefixMapper::New() {
    VTK_STANDARD_NEW_BODY(PrefixMapper);
}

void PrefixMapper::BuildBufferObjects(vtkRenderer* ren, vtkActor* act) {
    ++uploads;
    Superclass::BuildBufferObjects(ren, act);
}

void PrefixMapper::RenderPieceDraw(vtkRenderer* ren, vtkActor* act) {
    vtkOpenGLIndexBufferObject* ibo = this->Primitives[PrimitivePoints].IBO;
    const std::size_t full = ibo->IndexCount;
    ibo->IndexCount = std::min(full, limit);
    Superclass::RenderPieceDraw(ren, act);
    ibo->IndexCount = full;
}

Chunk::Chunk(vtkProperty* shared, vtkLookupTable* lut) {
    points->SetDataTypeToFloat();
    heights->SetName("height");
    doses->SetName("dose");
    labels->SetName("label");
    data->SetPoints(points);
    data->SetVerts(verts);
    data->GetPointData()->AddArray(doses);
    data->GetPointData()->AddArray(labels);
    data->GetPointData()->SetScalars(heights);
    mapper->SetInputData(data);
    mapper->SetLookupTable(lut);
    mapper->UseLookupTableScalarRangeOff();
    mapper->SetColorModeToMapScalars();
    mapper->SetScalarModeToUsePointData();
    actor->SetMapper(mapper);
    actor->SetProperty(shared);  // flat colour and point size follow the view's
}

void Chunk::rebuildVerts() {
    const auto n = static_cast<std::uint32_t>(size());
    const LodOrder lod = lodOrder(n);
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->SetNumberOfValues(vtkIdType(n) + 1);
    connectivity->SetNumberOfValues(vtkIdType(n));
    for (std::uint32_t k = 0; k < n; ++k) {
        offsets->SetValue(k, k);
        connectivity->SetValue(k, lod.order[k]);
    }
    offsets->SetValue(n, n);
    verts->SetData(offsets, connectivity);
    points->Modified();
    heights->Modified();
    doses->Modified();
    labels->Modified();
    verts->Modified();
    data->Modified();
}

}  // namespace detail

CloudView::Vtk::Vtk(CloudView* view) {
    window->AddRenderer(renderer);
    // We blit VTK's display framebuffer into Qt's ourselves (paintGL), after Render().
    window->SetFrameBlitModeToNoBlit();
    window->SetMultiSamples(0);
    window->SetReadyForRendering(false);
    // VTK asks the window to make its context current, and whether it is: answer with Qt's
    // context on its own surface (not QOpenGLWidget::makeCurrent(), which rebinds Qt's
    // framebuffer behind VTK's state cache and gives a blank image).
    make_current->SetClientData(view);
    make_current->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
        auto* v = static_cast<CloudView*>(self);
        if (QOpenGLContext* c = v->context()) c->makeCurrent(c->surface());
    });
    is_current->SetClientData(view);
    is_current->SetCallback([](vtkObject*, unsigned long, void* self, void* call) {
        auto* v = static_cast<CloudView*>(self);
        *static_cast<bool*>(call) =
            v->context() != nullptr && QOpenGLContext::currentContext() == v->context();
    });
    supports_gl->SetCallback(
        [](vtkObject*, unsigned long, void*, void* call) { *static_cast<int*>(call) = 1; });
    is_direct->SetCallback(
        [](vtkObject*, unsigned long, void*, void* call) { *static_cast<int*>(call) = 1; });
    window->AddObserver(vtkCommand::WindowMakeCurrentEvent, make_current);
    window->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);
    window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, supports_gl);
    window->AddObserver(vtkCommand::WindowIsDirectEvent, is_direct);

    // Viridis, the same ramp as the 2D map's legend.
    lut->SetNumberOfTableValues(HeightColourRamp::kSteps);
    for (int i = 0; i < HeightColourRamp::kSteps; ++i) {
        const QRgb c =
            HeightColourRamp::viridis(static_cast<double>(i) / (HeightColourRamp::kSteps - 1));
        lut->SetTableValue(i, qRed(c) / 255.0, qGreen(c) / 255.0, qBlue(c) / 255.0, 1.0);
    }
    lut->Build();
    dose_lut->SetNumberOfTableValues(HeightColourRamp::kSteps);
    for (int i = 0; i < HeightColourRamp::kSteps; ++i) {
        const auto c = doseRampRgb(static_cast<double>(i) / (HeightColourRamp::kSteps - 1));
        dose_lut->SetTableValue(i, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, 1.0);
    }
    dose_lut->SetNanColor(0.45, 0.45, 0.45, 1.0);  // no sample within reach: neutral grey
    dose_lut->Build();
    // The label table follows the owner's palette (CloudView::setLabelPalette()).
    path_doses->SetName("dose");
    path.data->GetPointData()->SetScalars(path_doses);
    path.mapper->SetLookupTable(dose_lut);
    path.mapper->UseLookupTableScalarRangeOff();
    path.mapper->SetColorModeToMapScalars();
    path.mapper->SetScalarModeToUsePointData();
    cloud_property->SetColor(0.85, 0.85, 0.85);
    cloud_property->SetLighting(false);

    scan.actor->GetProperty()->SetColor(1.0, 0.2, 0.2);  // the live scan: red, larger
    scan.actor->GetProperty()->SetPointSize(3);
    scan.actor->GetProperty()->SetLighting(false);
    vehicle.actor->GetProperty()->SetColor(1.0, 0.55, 0.0);
    vehicle.actor->GetProperty()->SetLineWidth(3);
    vehicle.actor->GetProperty()->SetPointSize(8);
    vehicle.actor->GetProperty()->SetLighting(false);
    path.actor->GetProperty()->SetColor(0.2, 0.8, 1.0);
    path.actor->GetProperty()->SetLineWidth(2);
    path.actor->GetProperty()->SetLighting(false);
    picks.actor->GetProperty()->SetColor(1.0, 0.0, 1.0);
    picks.actor->GetProperty()->SetPointSize(10);
    picks.actor->GetProperty()->SetLineWidth(2);
    picks.actor->GetProperty()->SetLighting(false);
    route.actor->GetProperty()->SetLineWidth(3);
    route.actor->GetProperty()->SetPointSize(12);
    route.actor->GetProperty()->SetLighting(false);
    ellipsoids.actor->GetProperty()->SetLineWidth(2);
    ellipsoids.actor->GetProperty()->SetLighting(false);
    for (detail::Layer* l : {&scan, &vehicle, &path, &picks, &route, &ellipsoids})
        renderer->AddActor(l->actor);

    edl_pass->SetDelegatePass(basic_pass);
}

}  // namespace kestrel::widgets
