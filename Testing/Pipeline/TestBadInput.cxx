// The filters on the bad-input corpus: an error naming the problem, RequestData failing,
// and the same filter working again on a valid input afterwards.
#include "SurfaceIO.h"
#include "vtkHTTetrahedralize.h"

#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkSphereSource.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace
{
struct ErrorText
{
  std::string text;
  static void callback(vtkObject*, unsigned long, void* self, void* message)
  {
    static_cast<ErrorText*>(self)->text += static_cast<const char*>(message);
  }
};

struct Case
{
  std::string file, outcome, pattern;
};

std::vector<Case> corpus()
{
  std::ifstream table(std::string(HT_BAD_INPUT_DIR) + "/expected.tsv");
  std::vector<Case> cases;
  std::string line;
  while (std::getline(table, line))
  {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream fields(line);
    Case c;
    std::getline(fields, c.file, '\t');
    std::getline(fields, c.outcome, '\t');
    std::getline(fields, c.pattern, '\t');
    cases.push_back(c);
  }
  return cases;
}
}

TEST(BadInput, FiltersReportTheProblemAndStayUsable)
{
  const std::vector<Case> cases = corpus();
  ASSERT_GT(cases.size(), 10u);
  vtkNew<vtkHTTetrahedralize> filter;
  ErrorText errors;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(&ErrorText::callback);
  observer->SetClientData(&errors);
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  filter->AddObserver(vtkCommand::WarningEvent, observer);
  vtkNew<vtkSphereSource> valid;
  valid->Update();

  for (const Case& c : cases)
  {
    std::string readError;
    vtkSmartPointer<vtkDataObject> data = readMesh(std::string(HT_BAD_INPUT_DIR) + "/" + c.file, readError);
    if (!data)
    {
      // Unreadable files are the CLI's concern; the message must still name the problem.
      EXPECT_NE(readError.find(c.pattern), std::string::npos) << c.file << ": " << readError;
      continue;
    }
    errors.text.clear();
    filter->SetInputData(asSurface(data));
    const int ok = filter->GetExecutive()->Update();
    if (c.outcome == "fail")
    {
      EXPECT_EQ(ok, 0) << c.file;
      EXPECT_NE(errors.text.find(c.pattern), std::string::npos) << c.file << ": " << errors.text;
    }
    else
    {
      EXPECT_EQ(ok, 1) << c.file << ": " << errors.text;
      EXPECT_NE(errors.text.find(c.pattern), std::string::npos) << c.file << ": " << errors.text;
      EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0) << c.file;
    }
    // The pipeline stays usable: a valid surface right after works.
    errors.text.clear();
    filter->SetInputConnection(valid->GetOutputPort());
    EXPECT_EQ(filter->GetExecutive()->Update(), 1) << "after " << c.file << ": " << errors.text;
    EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0) << "after " << c.file;
  }
}

TEST(BadInput, TetrahedralizeRefusesASizeThatCannotFit)
{
  vtkNew<vtkHTTetrahedralize> filter;
  ErrorText errors;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(&ErrorText::callback);
  observer->SetClientData(&errors);
  filter->AddObserver(vtkCommand::ErrorEvent, observer);
  vtkNew<vtkSphereSource> sphere;
  filter->SetInputConnection(sphere->GetOutputPort());
  EXPECT_FALSE(filter->GetIgnoreMemoryEstimate());
  filter->SetTargetVertices(100000000);
  EXPECT_EQ(filter->GetExecutive()->Update(), 0);
  EXPECT_NE(errors.text.find("not enough memory: a mesh of about 100000000 vertices"), std::string::npos)
    << errors.text;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0);
  errors.text.clear();
  filter->SetTargetVertices(0);
  EXPECT_EQ(filter->GetExecutive()->Update(), 1) << errors.text;
  EXPECT_GT(filter->GetOutput()->GetNumberOfCells(), 0);
}
