// Progress and cancel as ParaView sees them: a vtkCommand::ProgressEvent observer on each
// filter receives increasing fractions through the run, and setting AbortExecute from the
// observer stops the filter with an error, after which a new run of the same filter works.
#include "vtkHTBoundaryPartition.h"
#include "vtkHTCheckerboard.h"
#include "vtkHTCuboidMap.h"
#include "vtkHTFieldTransfer.h"
#include "vtkHTHarmonicForms.h"
#include "vtkHTHexMesh.h"
#include "vtkHTMorph.h"
#include "vtkHTStructureTransfer.h"
#include "vtkHTTetrahedralize.h"

#include "vtkCallbackCommand.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkStructuredGrid.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace
{
// Records every ProgressEvent and error of one algorithm; optionally sets AbortExecute once
// the progress passes abortAt (as ParaView's cancel button does).
struct Watcher
{
  std::vector<double> fractions;
  std::vector<std::string> texts; // the algorithm's progress text at each event
  std::vector<std::string> errors;
  double abortAt = 2.0; // > 1: never
  bool aborted = false;

  static void onProgress(vtkObject* caller, unsigned long, void* clientData, void* callData)
  {
    auto* self = static_cast<Watcher*>(clientData);
    const double fraction = *static_cast<double*>(callData);
    self->fractions.push_back(fraction);
    const char* text = static_cast<vtkAlgorithm*>(caller)->GetProgressText();
    self->texts.emplace_back(text ? text : "");
    // Once, as a user presses cancel once.
    if (fraction >= self->abortAt && !self->aborted)
    {
      self->aborted = true;
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  static void onError(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    static_cast<Watcher*>(clientData)->errors.emplace_back(static_cast<const char*>(callData));
  }
  void watch(vtkAlgorithm* algorithm)
  {
    vtkNew<vtkCallbackCommand> progress;
    progress->SetCallback(&Watcher::onProgress);
    progress->SetClientData(this);
    algorithm->AddObserver(vtkCommand::ProgressEvent, progress);
    vtkNew<vtkCallbackCommand> error;
    error->SetCallback(&Watcher::onError);
    error->SetClientData(this);
    algorithm->AddObserver(vtkCommand::ErrorEvent, error);
  }
  void reset()
  {
    fractions.clear();
    texts.clear();
    errors.clear();
    aborted = false;
  }
  // Values strictly between 0 and 1.
  std::set<double> interior() const
  {
    std::set<double> values;
    for (double f : fractions)
      if (f > 0 && f < 1)
        values.insert(f);
    return values;
  }
};

void expectMonotonic(const Watcher& w, size_t minInterior, const char* name, const std::string& label)
{
  ASSERT_FALSE(w.fractions.empty()) << name;
  for (size_t i = 1; i < w.fractions.size(); ++i)
    EXPECT_GE(w.fractions[i], w.fractions[i - 1]) << name << " step " << i;
  EXPECT_GE(w.interior().size(), minInterior) << name;
  EXPECT_DOUBLE_EQ(w.fractions.back(), 1.0) << name;
  // ParaView's status bar shows the progress text: the filter's menu label and its stage.
  for (size_t i = 0; i < w.texts.size(); ++i)
    if (w.fractions[i] > 0 && w.fractions[i] < 1)
    {
      EXPECT_EQ(w.texts[i].rfind(label + ": ", 0), 0u) << name << " step " << i << ": '" << w.texts[i] << "'";
      EXPECT_GT(w.texts[i].size(), label.size() + 2) << name << " step " << i;
    }
  EXPECT_TRUE(w.errors.empty()) << name << ": " << (w.errors.empty() ? "" : w.errors.front());
}

vtkSmartPointer<vtkPolyData> ellipsoid(double a, double b, double c)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(24);
  sphere->SetPhiResolution(12);
  vtkNew<vtkTransform> scale;
  scale->Scale(a, b, c);
  vtkNew<vtkTransformPolyDataFilter> transform;
  transform->SetInputConnection(sphere->GetOutputPort());
  transform->SetTransform(scale);
  transform->Update();
  return transform->GetOutput();
}

// The four parameterization filters, watched.
struct Chain
{
  vtkNew<vtkHTTetrahedralize> tetrahedralize;
  vtkNew<vtkHTBoundaryPartition> partition;
  vtkNew<vtkHTHarmonicForms> forms;
  vtkNew<vtkHTCuboidMap> cuboid;
  Watcher wTets, wPartition, wForms, wCuboid;

  explicit Chain(vtkPolyData* surface, int vertices = 1500)
  {
    tetrahedralize->SetInputData(surface);
    tetrahedralize->SetTargetVertices(vertices);
    partition->SetInputConnection(tetrahedralize->GetOutputPort());
    forms->SetInputConnection(partition->GetOutputPort());
    cuboid->SetInputConnection(forms->GetOutputPort());
    wTets.watch(tetrahedralize);
    wPartition.watch(partition);
    wForms.watch(forms);
    wCuboid.watch(cuboid);
  }
};
}

TEST(Progress, EveryParameterizationFilterReportsIncreasingFractions)
{
  Chain chain(ellipsoid(1.5, 1.0, 0.8));
  chain.cuboid->Update();
  ASSERT_GT(chain.cuboid->GetOutput()->GetNumberOfPoints(), 0);
  // Tetrahedralize: prepare, TetGen, boundary. Partition: partition, flat elements.
  // Forms: assembly and one per solve. Cuboid map: scale, integrate, quality, arrays.
  expectMonotonic(chain.wTets, 2, "tetrahedralize", "HT Tetrahedralize");
  expectMonotonic(chain.wPartition, 2, "partition", "HT Boundary Partition");
  expectMonotonic(chain.wForms, 4, "harmonic forms", "HT Harmonic Forms");
  expectMonotonic(chain.wCuboid, 3, "cuboid map", "HT Cuboid Map");

  vtkNew<vtkHTCheckerboard> checkerboard;
  Watcher wChecker;
  wChecker.watch(checkerboard);
  checkerboard->SetInputConnection(chain.cuboid->GetOutputPort());
  checkerboard->Update();
  expectMonotonic(wChecker, 1, "checkerboard", "HT Checkerboard");

  vtkNew<vtkHTHexMesh> hex;
  Watcher wHex;
  wHex.watch(hex);
  hex->SetInputConnection(chain.cuboid->GetOutputPort());
  hex->SetDimensions(5, 5, 5);
  hex->Update();
  expectMonotonic(wHex, 2, "hex mesh", "HT Hex Mesh");
}

TEST(Progress, TransferFiltersReportIncreasingFractions)
{
  Chain source(ellipsoid(1.0, 1.0, 1.0), 1200);
  Chain target(ellipsoid(1.6, 1.0, 0.8), 1200);
  vtkNew<vtkHTStructureTransfer> transfer;
  Watcher wTransfer;
  wTransfer.watch(transfer);
  transfer->SetInputConnection(0, source.cuboid->GetOutputPort());
  transfer->SetInputConnection(1, target.cuboid->GetOutputPort());
  transfer->SetInputData(2, ellipsoid(0.4, 0.4, 0.4));
  transfer->SetArapIterations(4);
  transfer->Update();
  // Locators, ARAP start, and one per ARAP iteration.
  expectMonotonic(wTransfer, 5, "structure transfer", "HT Structure Transfer");

  vtkNew<vtkHTMorph> morph;
  Watcher wMorph;
  wMorph.watch(morph);
  morph->SetInputConnection(0, source.cuboid->GetOutputPort());
  morph->SetInputConnection(1, target.cuboid->GetOutputPort());
  morph->UpdateTimeStep(0.5);
  expectMonotonic(wMorph, 2, "morph", "HT Morph");

  vtkNew<vtkHTFieldTransfer> field;
  Watcher wField;
  wField.watch(field);
  field->SetInputConnection(0, source.cuboid->GetOutputPort());
  field->SetInputConnection(1, target.cuboid->GetOutputPort());
  field->Update();
  expectMonotonic(wField, 3, "field transfer", "HT Field Transfer");
}

// Aborting each filter of the chain in turn, at its first interior progress report: the
// filter reports an error and gives an empty output; re-running the pipeline (as
// ParaView's Apply does) gives a full result again.
TEST(Progress, AbortStopsTheFilterAndTheNextRunWorks)
{
  Chain chain(ellipsoid(1.5, 1.0, 0.8));
  Watcher* watchers[4] = { &chain.wTets, &chain.wPartition, &chain.wForms, &chain.wCuboid };
  const char* names[4] = { "tetrahedralize", "partition", "harmonic forms", "cuboid map" };
  vtkAlgorithm* filters[4] = { chain.tetrahedralize, chain.partition, chain.forms, chain.cuboid };
  for (int k = 0; k < 4; ++k)
  {
    for (Watcher* w : watchers)
      w->reset();
    watchers[k]->abortAt = 1e-9;
    filters[k]->Modified();
    chain.cuboid->Update();
    EXPECT_FALSE(watchers[k]->errors.empty()) << names[k] << " did not report the cancellation";
    if (!watchers[k]->errors.empty())
      EXPECT_NE(watchers[k]->errors.front().find("ancel"), std::string::npos)
        << names[k] << ": " << watchers[k]->errors.front();
    // The cancelled filter's output is empty (a failed filter stops the update there, so
    // the filters after it keep their previous outputs, as for any VTK error).
    EXPECT_EQ(vtkDataSet::SafeDownCast(filters[k]->GetOutputDataObject(0))->GetNumberOfPoints(), 0) << names[k];
    // It stopped at once: after the fraction that triggered the abort, only the
    // executive's closing 1.0.
    const std::vector<double>& f = watchers[k]->fractions;
    const auto trigger = std::find_if(f.begin(), f.end(), [](double x) { return x >= 1e-9; });
    ASSERT_NE(trigger, f.end()) << names[k];
    EXPECT_LT(*trigger, 1.0) << names[k];
    for (auto it = trigger + 1; it != f.end(); ++it)
      EXPECT_EQ(*it, 1.0) << names[k] << ": progress " << *it << " after the abort";

    for (Watcher* w : watchers)
      w->reset();
    watchers[k]->abortAt = 2.0;
    filters[k]->Modified();
    chain.cuboid->Update();
    EXPECT_TRUE(watchers[k]->errors.empty()) << names[k] << " after the abort: "
                                             << (watchers[k]->errors.empty() ? "" : watchers[k]->errors.front());
    EXPECT_GT(chain.cuboid->GetOutput()->GetNumberOfPoints(), 0) << names[k] << " after the abort";
    EXPECT_NE(chain.cuboid->GetOutput()->GetPointData()->GetArray("UVW"), nullptr) << names[k];
  }
}

TEST(Progress, AbortDuringArapIterations)
{
  Chain source(ellipsoid(1.0, 1.0, 1.0), 1200);
  Chain target(ellipsoid(1.6, 1.0, 0.8), 1200);
  vtkNew<vtkHTStructureTransfer> transfer;
  Watcher w;
  w.watch(transfer);
  transfer->SetInputConnection(0, source.cuboid->GetOutputPort());
  transfer->SetInputConnection(1, target.cuboid->GetOutputPort());
  transfer->SetInputData(2, ellipsoid(0.4, 0.4, 0.4));
  transfer->SetArapIterations(20);
  // Past the start of ARAP (0.1 + 0.2 * 0.9 = 0.28) and before its end.
  w.abortAt = 0.5;
  transfer->Update();
  ASSERT_FALSE(w.errors.empty());
  EXPECT_NE(w.errors.front().find("cancelled"), std::string::npos) << w.errors.front();
  // The ARAP iteration after the one that saw the abort did not run: no progress between
  // 0.5 and the executive's closing 1.0.
  for (double f : w.fractions)
    EXPECT_TRUE(f <= 0.5 + 0.7 / 20 || f == 1.0) << f;
  EXPECT_EQ(vtkPolyData::SafeDownCast(transfer->GetOutputDataObject(0))->GetNumberOfPoints(), 0);

  w.reset();
  w.abortAt = 2.0;
  transfer->Modified();
  transfer->Update();
  EXPECT_TRUE(w.errors.empty());
  EXPECT_GT(vtkPolyData::SafeDownCast(transfer->GetOutputDataObject(0))->GetNumberOfPoints(), 0);
}
