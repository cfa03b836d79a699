// CloudView's appearance: the colour modes (height, flat, dose, label) with their ranges, the dose
// field and label palette behind them and the per-point readouts of both, the point size, eye-dome
// lighting and the background.
#include "kestrel/widgets/cloud_view.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>

#include <vtkPointData.h>

#include "cloud_view_vtk.h"

namespace kestrel::widgets {

void CloudView::setColourMode(ColourMode mode) {
    colour_mode_ = mode;
    applyColourMode();
}

// Height and Dose share the cloud's mappers: the mode picks the active array, table and range.
void CloudView::applyColourMode() {
    Vtk& v = *vtk_;
    const bool dose = colour_mode_ == ColourMode::Dose;
    const bool label = colour_mode_ == ColourMode::Label;
    const bool scalars = colour_mode_ != ColourMode::Flat;
    const char* array = dose ? "dose" : label ? "label" : "height";
    vtkLookupTable* lut = dose ? v.dose_lut.Get() : label ? v.label_lut.Get() : v.lut.Get();
    // Label k maps to entry k: the range puts each integer in the middle of its entry.
    const double classes = static_cast<double>(std::max<std::size_t>(1, label_palette_.size()));
    const double low = dose ? dose_low_ : label ? -0.5 : height_low_;
    const double high = dose ? dose_high_ : label ? classes - 0.5 : height_high_;
    // Called on every append (for the new chunk): a chunk already in the mode must keep its
    // uploaded buffers. The mappers' setters leave VTK's modification times alone for an
    // unchanged value, but SetActiveScalars() marks the point data modified even then (checked
    // on VTK 9.1), which may make VTK rebuild every chunk: switch only when the mode did.
    for (const auto& c : v.chunks) {
        vtkDataArray* wanted = dose    ? static_cast<vtkDataArray*>(c->doses.Get())
                               : label ? static_cast<vtkDataArray*>(c->labels.Get())
                                       : static_cast<vtkDataArray*>(c->heights.Get());
        if (c->data->GetPointData()->GetScalars() != wanted)
            c->data->GetPointData()->SetActiveScalars(array);
        detail::PrefixMapper& m = *c->mapper;
        m.SetScalarVisibility(scalars);
        m.SetLookupTable(lut);
        m.SetScalarRange(low, high);
    }
    v.path.mapper->SetScalarVisibility(dose);
    v.path.mapper->SetScalarRange(dose_low_, dose_high_);
    update();
}

void CloudView::setLabelPalette(const std::vector<LabelClass>& palette) {
    label_palette_.assign(
        palette.begin(),
        palette.begin() + static_cast<std::ptrdiff_t>(std::min<std::size_t>(palette.size(), 256)));
    vtkLookupTable& lut = *vtk_->label_lut;
    const auto n = static_cast<vtkIdType>(std::max<std::size_t>(1, label_palette_.size()));
    lut.SetNumberOfTableValues(n);
    const QColor none = QColor::fromRgb(kUnlabelledRgb);
    for (vtkIdType k = 0; k < n; ++k) {
        const QColor c = k < static_cast<vtkIdType>(label_palette_.size())
                             ? label_palette_[static_cast<std::size_t>(k)].colour
                             : none;
        lut.SetTableValue(k, c.redF(), c.greenF(), c.blueF(), 1.0);
    }
    lut.SetTableRange(-0.5, static_cast<double>(n) - 0.5);
    // A label past the palette: the unlabelled grey, not the last class's colour.
    lut.SetAboveRangeColor(none.redF(), none.greenF(), none.blueF(), 1.0);
    lut.UseAboveRangeColorOn();
    lut.Build();
    lut.Modified();
    applyColourMode();
}

std::uint8_t CloudView::pointLabel(std::size_t i) const {
    const std::size_t k = i / kLodChunkPoints;
    if (k >= vtk_->chunks.size() || i % kLodChunkPoints >= vtk_->chunks[k]->size()) return 0;
    return vtk_->chunks[k]->labels->GetValue(static_cast<vtkIdType>(i % kLodChunkPoints));
}

void CloudView::setDoseField(DoseField field) {
    dose_field_ = std::move(field);
    Vtk& v = *vtk_;
    for (const auto& c : v.chunks) {
        const std::size_t n = c->size();
        const float* xyz = c->xyz();
        for (std::size_t i = 0; i < n; ++i)
            c->doses->SetValue(static_cast<vtkIdType>(i),
                               static_cast<float>(dose_field_.rateAt(
                                   Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]))));
        c->doses->Modified();
        c->data->Modified();
    }
    v.path_doses->SetNumberOfValues(static_cast<vtkIdType>(path_.size()));
    for (std::size_t i = 0; i < path_.size(); ++i)
        v.path_doses->SetValue(static_cast<vtkIdType>(i),
                               static_cast<float>(dose_field_.rateAt(path_[i])));
    v.path_doses->Modified();
    v.path.modified();
    applyColourMode();
    emit doseFieldChanged();
}

double CloudView::pointDose(std::size_t i) const {
    // Every chunk but the last is full.
    const std::size_t k = i / kLodChunkPoints;
    if (k >= vtk_->chunks.size() || i % kLodChunkPoints >= vtk_->chunks[k]->size())
        return std::numeric_limits<double>::quiet_NaN();
    return vtk_->chunks[k]->doses->GetValue(static_cast<vtkIdType>(i % kLodChunkPoints));
}

bool CloudView::setDoseRange(double low, double high) {
    if (!(low < high) || !std::isfinite(low) || !std::isfinite(high)) return false;
    dose_low_ = low;
    dose_high_ = high;
    applyColourMode();
    return true;
}

bool CloudView::setHeightRange(double low_m, double high_m) {
    if (!(low_m < high_m) || !std::isfinite(low_m) || !std::isfinite(high_m)) return false;
    height_low_ = low_m;
    height_high_ = high_m;
    applyColourMode();
    return true;
}

void CloudView::setFlatColour(const QColor& c) {
    vtk_->cloud_property->SetColor(c.redF(), c.greenF(), c.blueF());
    update();
}

void CloudView::setPointSize(double pixels) {
    point_size_ = std::clamp(pixels, 1.0, 20.0);
    vtk_->cloud_property->SetPointSize(static_cast<float>(point_size_));
    update();
}

void CloudView::setEyeDomeLighting(bool on) {
    edl_ = on;  // paintGL attaches or detaches the pass (it may also be off while moving)
    update();
}

void CloudView::setBackground(const QColor& c) {
    vtk_->renderer->SetBackground(c.redF(), c.greenF(), c.blueF());
    update();
}

}  // namespace kestrel::widgets
