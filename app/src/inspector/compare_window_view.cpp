// CompareWindow's 3D view: the preview before a run, the labelled result after it, the cluster
// markers and the legend, and the keys that nudge B in manual alignment. The form, the loading
// and the run are compare_window.cpp.
#include <QDoubleSpinBox>
#include <QEvent>
#include <QKeyEvent>
#include <QTableWidget>
#include <cmath>
#include <set>

#include "kestrel/station/inspector/compare_window.h"
#include "kestrel/widgets/cloud_dose.h"
#include "kestrel/widgets/cloud_view.h"
#include "kestrel/widgets/colour_legend.h"

namespace kestrel::station {

using widgets::CloudView;

namespace {

const QColor kPreviewA(150, 170, 200), kPreviewB(255, 51, 51);

// The screen's right and up directions laid on the ground (unit, world xy): how a nudge from the
// view moves B. Up is the view direction on the ground, or — looking straight down, where that
// vanishes — the screen's up.
std::pair<Eigen::Vector3d, Eigen::Vector3d> groundAxes(const widgets::CameraPose& pose) {
    auto flat = [](Eigen::Vector3d v) {
        v.z() = 0;
        return v.norm() > 1e-6 ? Eigen::Vector3d(v.normalized()) : Eigen::Vector3d::Zero();
    };
    Eigen::Vector3d up = flat(pose.forward());
    if (up.isZero()) up = flat(pose.upOrtho());
    if (up.isZero()) up = Eigen::Vector3d::UnitX();
    const Eigen::Vector3d right(up.y(), -up.x(), 0);  // up turned 90° clockwise seen from above
    return {right, up};
}

}  // namespace

bool CompareWindow::eventFilter(QObject* watched, QEvent* event) {
    if (watched == view_ && event->type() == QEvent::KeyPress && manualAlignment() && !running()) {
        if (nudge(static_cast<QKeyEvent*>(event)->key(),
                  static_cast<QKeyEvent*>(event)->modifiers()))
            return true;
    }
    return QWidget::eventFilter(watched, event);
}

bool CompareWindow::nudge(int key, Qt::KeyboardModifiers modifiers) {
    const double scale = (modifiers & Qt::ShiftModifier) ? 10 : 1;
    const double step = init_[0]->singleStep() * scale;
    const auto [right, up] = groundAxes(view_->cameraPose());
    Eigen::Vector3d shift = Eigen::Vector3d::Zero();
    double turn = 0;
    switch (key) {
        case Qt::Key_Left:
            shift = -step * right;
            break;
        case Qt::Key_Right:
            shift = step * right;
            break;
        case Qt::Key_Up:
            shift = step * up;
            break;
        case Qt::Key_Down:
            shift = -step * up;
            break;
        case Qt::Key_PageUp:
            shift = Eigen::Vector3d(0, 0, step);
            break;
        case Qt::Key_PageDown:
            shift = Eigen::Vector3d(0, 0, -step);
            break;
        case Qt::Key_BracketLeft:
            turn = init_[3]->singleStep() * scale;  // anticlockwise seen from above
            break;
        case Qt::Key_BracketRight:
            turn = -init_[3]->singleStep() * scale;
            break;
        default:
            return false;
    }
    for (int i = 0; i < 3; ++i)
        if (shift[i] != 0) init_[i]->setValue(init_[i]->value() + shift[i]);
    if (turn != 0) init_[3]->setValue(init_[3]->value() + turn);
    return true;
}

const std::vector<ComparePoint>& CompareWindow::pointsOfKind(CompareCluster::Kind kind) const {
    switch (kind) {
        case CompareCluster::Kind::Appeared:
            return appeared_;
        case CompareCluster::Kind::Disappeared:
            return disappeared_;
        case CompareCluster::Kind::NotObserved:
            break;
    }
    return not_observed_;
}

QColor CompareWindow::previewColour(bool reference) {
    return reference ? kPreviewA : kPreviewB;
}

QColor CompareWindow::labelColour(int label) {
    switch (label) {
        case kAppeared:
            return QColor(60, 200, 90);  // green: new in B
        case kDisappeared:
            return QColor(80, 140, 255);  // blue: gone from A
        case kMoved:
            return QColor(255, 170, 0);  // amber: both ends of a move
        case kNotObserved:
            return QColor(190, 110, 230);  // violet: seen by one flight only, no change
        default:
            return QColor::fromRgb(CloudView::kUnlabelledRgb);  // unchanged: grey
    }
}

QString CompareWindow::clusterKindText(int row) const {
    if (!result_ || row < 0 || row >= static_cast<int>(result_->clusters.size())) return QString();
    switch (result_->clusters[static_cast<std::size_t>(row)].kind) {
        case CompareCluster::Kind::Appeared:
            return tr("appeared");
        case CompareCluster::Kind::Disappeared:
            return tr("disappeared");
        case CompareCluster::Kind::NotObserved:
            break;
    }
    return tr("not observed");
}

void CompareWindow::updateLegend() {
    if (showing_result_) {
        legend_->setTitle(tr("Changes"));
        std::vector<widgets::ColourLegend::Entry> entries{
            {labelColour(kUnchanged), tr("unchanged (A and aligned B)")},
            {labelColour(kAppeared), tr("appeared (in B only)")},
            {labelColour(kDisappeared), tr("disappeared (in A only)")},
            {labelColour(kMoved), tr("moved (both places)")}};
        if (result_ && result_->visibility_checked)
            entries.push_back({labelColour(kNotObserved),
                               tr("not observed (the other flight never looked there)")});
        entries.push_back({kPreviewB, tr("selected cluster")});
        legend_->setEntries(entries);
    } else {
        legend_->setTitle(tr("Preview"));
        legend_->setEntries(
            {{kPreviewA, tr("reference A")},
             {kPreviewB, tr("new B, with the manual alignment applied (before the comparison)")}});
    }
}

// Each cluster's centre marked "#n kind" in its kind's colour (moved for either end of a move),
// the shown one highlighted; none while the preview is up.
void CompareWindow::updateClusterMarkers() {
    if (!showing_result_ || !result_) {
        view_->clearMarkers(QLatin1String(kClusterMarkers));
        return;
    }
    std::vector<widgets::CloudMarker> markers;
    const CompareResult& r = *result_;
    for (int row = 0; row < static_cast<int>(r.clusters.size()); ++row) {
        const CompareCluster& c = r.clusters[static_cast<std::size_t>(row)];
        widgets::CloudMarker m;
        m.position = c.centroid;
        m.highlighted = row == shown_cluster_;
        if (const CompareMove* mv = r.moveOf(row)) {
            m.colour = labelColour(kMoved);
            m.text = mv->from == row ? tr("#%1 moved to #%2").arg(row + 1).arg(mv->to + 1)
                                     : tr("#%1 moved from #%2").arg(row + 1).arg(mv->from + 1);
        } else {
            m.colour = labelColour(c.kind == CompareCluster::Kind::Appeared      ? kAppeared
                                   : c.kind == CompareCluster::Kind::Disappeared ? kDisappeared
                                                                                 : kNotObserved);
            m.text = tr("#%1 %2").arg(row + 1).arg(clusterKindText(row));
        }
        markers.push_back(std::move(m));
    }
    view_->setMarkers(QLatin1String(kClusterMarkers), std::move(markers));
}

// Before a run (or after the inputs changed): A in the cloud layer, flat; B with the manual
// guess applied (identity in automatic mode) in the overlay layer, red — so the operator sees the
// guess land before running.
void CompareWindow::updatePreview() {
    if (showing_result_) return;
    // A is drawn again only when it changed or the view held the result: a nudge moves B alone
    // (a 10⁶-point A is not re-uploaded at every key press).
    if (!preview_holds_a_) {
        view_->clearPoints();
        view_->setColourMode(CloudView::ColourMode::Flat);
        view_->appendPoints(a_);
        preview_holds_a_ = true;
        shown_cluster_ = -1;
    }
    const Eigen::Matrix4d guess =
        manualAlignment() ? manualTransform(manualInit()) : Eigen::Matrix4d::Identity();
    view_->setScan(transformed(b_, guess));
    retranslateUi();
}

// After a run: A and B aligned by the result in the cloud layer, each point labelled with its
// change kind (see the header), nothing in the overlay until a cluster is picked.
void CompareWindow::showResult() {
    showing_result_ = true;
    preview_holds_a_ = false;
    shown_cluster_ = -1;
    view_->clearPoints();
    view_->setScan({});
    // The points of the clusters that are an end of a move.
    std::set<ComparePoint> moved;
    for (const CompareMove& m : result_->moves)
        for (const int index : {m.from, m.to}) {
            const CompareCluster& k = result_->clusters[static_cast<std::size_t>(index)];
            const auto pts = pointsInCluster(pointsOfKind(k.kind), k, result_threshold_ / 2);
            moved.insert(pts.begin(), pts.end());
        }
    const std::vector<ComparePoint> b_aligned = transformed(b_, result_->b_to_a);
    view_->setColourMode(CloudView::ColourMode::Label);
    if (result_->visibility_checked) {
        // Logs: A and B are the previews (the scans re-projected), not the clouds the tool built
        // and compared, so none of their points is one of the tool's: they stay unchanged, and
        // the tool's change and not-observed points are drawn over them with their kinds.
        view_->appendPoints(a_, std::vector<std::uint8_t>(a_.size(), kUnchanged));
        view_->appendPoints(b_aligned, std::vector<std::uint8_t>(b_aligned.size(), kUnchanged));
        for (const auto* set : {&appeared_, &disappeared_, &not_observed_}) {
            const std::uint8_t kind = set == &appeared_      ? kAppeared
                                      : set == &disappeared_ ? kDisappeared
                                                             : kNotObserved;
            std::vector<std::uint8_t> labels(set->size(), kind);
            for (std::size_t i = 0; i < set->size(); ++i)
                if (kind != kNotObserved && moved.count((*set)[i])) labels[i] = kMoved;
            view_->appendPoints(*set, labels);
        }
        view_->setCameraPreset(widgets::CameraPreset::Perspective);
        retranslateUi();
        return;
    }
    // The kinds as a nearest-change lookup (its value: the label), reaching below the threshold.
    std::vector<widgets::DoseSample> samples;
    samples.reserve(appeared_.size() + disappeared_.size());
    for (const auto* set : {&appeared_, &disappeared_}) {
        const double kind = set == &appeared_ ? kAppeared : kDisappeared;
        for (const ComparePoint& p : *set)
            samples.push_back(
                {Eigen::Vector3d(p[0], p[1], p[2]), moved.count(p) ? double(kMoved) : kind});
    }
    const widgets::DoseField kinds(samples, std::min(kChangeReachM, result_threshold_ / 2));
    auto labelled = [&kinds](const std::vector<ComparePoint>& pts) {
        std::vector<std::uint8_t> labels(pts.size(), kUnchanged);
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const double k = kinds.rateAt(Eigen::Vector3d(pts[i][0], pts[i][1], pts[i][2]));
            if (std::isfinite(k)) labels[i] = static_cast<std::uint8_t>(k);
        }
        return labels;
    };
    view_->appendPoints(a_, labelled(a_));
    view_->appendPoints(b_aligned, labelled(b_aligned));
    view_->setCameraPreset(widgets::CameraPreset::Perspective);
    retranslateUi();
}

void CompareWindow::showCluster(int row) {
    if (!result_ || row < 0 || row >= static_cast<int>(result_->clusters.size())) return;
    const CompareCluster& c = result_->clusters[static_cast<std::size_t>(row)];
    // Its points drawn larger, in red — both ends of a move.
    auto points_of = [&](int index) {
        const CompareCluster& k = result_->clusters[static_cast<std::size_t>(index)];
        return pointsInCluster(pointsOfKind(k.kind), k, result_threshold_ / 2);
    };
    std::vector<ComparePoint> marked = points_of(row);
    if (const CompareMove* m = result_->moveOf(row)) {
        const auto other = points_of(m->from == row ? m->to : m->from);
        marked.insert(marked.end(), other.begin(), other.end());
    }
    if (showing_result_) view_->setScan(marked);
    // Frame the cluster with 1 m around it.
    widgets::CloudBounds b;
    b.add(c.min - Eigen::Vector3d::Constant(1.0));
    b.add(c.max + Eigen::Vector3d::Constant(1.0));
    const double aspect = view_->height() > 0 ? double(view_->width()) / view_->height() : 1.0;
    view_->setCameraPose(presetPose(widgets::CameraPreset::Perspective, b, aspect));
    if (table_->currentRow() != row) {
        const QSignalBlocker block(table_);
        table_->selectRow(row);
    }
    shown_cluster_ = row;
    updateClusterMarkers();
}

}  // namespace kestrel::station
