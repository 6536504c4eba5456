// SPDX-License-Identifier: BSD-3-Clause
// Composite inputs (issue 29): an image-data block of a multiblock is taken as its points exactly
// as a lone image is, with no error from the filter or the pipeline; a block the filters cannot
// use (a table) gets one error naming the block and why, its output block stays empty, the other
// blocks are processed, and the pipeline adds no "returned failure" of its own.
#include "TestLaplaceBeltramiInputs.h"

#include "vtkCompositeDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <functional>

namespace
{
/// A 20 x 20 image of spacing 1/19 (the unit square, 400 points) with the point array "Tag".
vtkSmartPointer<vtkImageData> MakeImage()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(20, 20, 1);
  image->SetSpacing(1.0 / 19.0, 1.0 / 19.0, 1.0);
  vtkNew<vtkDoubleArray> tag;
  tag->SetName("Tag");
  tag->SetNumberOfTuples(400);
  for (vtkIdType i = 0; i < 400; ++i)
  {
    tag->SetValue(i, static_cast<double>(i));
  }
  image->GetPointData()->AddArray(tag);
  return image;
}

struct Observed
{
  vtkNew<vtkTest::ErrorObserver> Filter;
  vtkNew<vtkTest::ErrorObserver> Pipeline;
};

/// Runs `filter` on `input`, its own messages and its executive's observed apart.
void Run(vtkAlgorithm* filter, vtkDataObject* input, Observed& observed)
{
  observed.Filter->Clear();
  observed.Pipeline->Clear();
  filter->AddObserver(vtkCommand::ErrorEvent, observed.Filter);
  filter->AddObserver(vtkCommand::WarningEvent, observed.Filter);
  filter->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observed.Pipeline);
  filter->SetInputDataObject(input);
  filter->Update();
}

/// Whether two point arrays hold the same values (the same computation on the same points: the
/// filters are deterministic, so exactly equal).
bool SameValues(vtkDataArray* a, vtkDataArray* b)
{
  if (!a || !b || a->GetNumberOfValues() != b->GetNumberOfValues())
  {
    std::cerr << "arrays differ in presence or size\n";
    return false;
  }
  for (vtkIdType i = 0; i < a->GetNumberOfValues(); ++i)
  {
    if (a->GetVariantValue(i).ToDouble() != b->GetVariantValue(i).ToDouble())
    {
      std::cerr << "value " << i << ": " << a->GetVariantValue(i).ToDouble() << " vs "
                << b->GetVariantValue(i).ToDouble() << "\n";
      return false;
    }
  }
  return true;
}

// Normals, Area Elements and Eigenvectors on a multiblock of an image (alone, then beside a
// cloud and inside a nested multiblock): no message from the filter or its executive, and the
// image block's output equals that of the lone image (same points, Tag, computed array).
bool TestImageBlock()
{
  struct Case
  {
    std::function<vtkSmartPointer<vtkLaplaceBeltramiFilter>()> Make;
    const char* Array;
  };
  const Case cases[] = {
    { [] { return vtkSmartPointer<vtkLaplaceBeltramiNormals>::New(); }, "Normals" },
    { [] { return vtkSmartPointer<vtkLaplaceBeltramiAreaElements>::New(); }, "AreaElement" },
    { [] { return vtkSmartPointer<vtkLaplaceBeltramiEigenvectors>::New(); }, "Eigenvector_001" },
  };
  for (const Case& c : cases)
  {
    auto image = MakeImage();
    auto lone = c.Make();
    Observed observed;
    Run(lone, image, observed);
    LB_CHECK(!observed.Filter->GetError() && !observed.Pipeline->GetError());
    auto* expected = vtkPolyData::SafeDownCast(lone->GetOutputDataObject(0));
    LB_CHECK(expected && expected->GetNumberOfPoints() == 400);

    vtkNew<vtkMultiBlockDataSet> alone, mixed, nested;
    alone->SetBlock(0, image);
    mixed->SetBlock(0, MakeSphereCloud(600));
    mixed->SetBlock(1, image);
    nested->SetBlock(0, MakeSphereCloud(600));
    vtkNew<vtkMultiBlockDataSet> inner;
    inner->SetBlock(0, image);
    nested->SetBlock(1, inner);
    vtkMultiBlockDataSet* inputs[] = { alone, mixed, nested };
    for (vtkMultiBlockDataSet* input : inputs)
    {
      auto filter = c.Make();
      Run(filter, input, observed);
      LB_CHECK(!observed.Filter->GetError() && !observed.Pipeline->GetError());
      auto* out = vtkMultiBlockDataSet::SafeDownCast(filter->GetOutputDataObject(0));
      LB_CHECK(out && out->GetNumberOfBlocks() == input->GetNumberOfBlocks());
      vtkDataObject* block = out->GetBlock(input->GetNumberOfBlocks() - 1);
      if (auto* innerOut = vtkMultiBlockDataSet::SafeDownCast(block))
      {
        block = innerOut->GetBlock(0);
      }
      auto* poly = vtkPolyData::SafeDownCast(block);
      LB_CHECK(poly && poly->GetNumberOfPoints() == 400);
      LB_CHECK(SameValues(poly->GetPointData()->GetArray("Tag"), image->GetPointData()->GetArray("Tag")));
      LB_CHECK(SameValues(
        poly->GetPointData()->GetArray(c.Array), expected->GetPointData()->GetArray(c.Array)));
    }
  }
  return true;
}

// A multiblock of a cloud, a table, an empty slot and an image, through Eigenvectors: one error,
// naming block 1 (the empty slot is not counted) as a vtkTable without points; the executive
// reports no failure; the cloud and the image get their eigenvectors and the table's output
// block is an empty vtkPolyData. A lone table still fails with the message of its own.
bool TestUnusableBlock()
{
  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> column;
  column->SetName("x");
  column->SetNumberOfTuples(10);
  column->Fill(1.0);
  table->AddColumn(column);
  vtkNew<vtkMultiBlockDataSet> input;
  input->SetBlock(0, MakeSphereCloud(600));
  input->SetBlock(1, table);
  input->SetBlock(2, nullptr);
  input->SetBlock(3, MakeImage());
  vtkNew<vtkLaplaceBeltramiEigenvectors> eigen;
  Observed observed;
  Run(eigen, input, observed);
  const std::string message = observed.Filter->GetErrorMessage();
  LB_CHECK(Contains(message, "Block 1 (of 3 non-empty blocks"));
  LB_CHECK(Contains(message, "is a vtkTable, which has no points"));
  LB_CHECK(message.find("Block ", message.find("Block 1") + 1) == std::string::npos); // once
  LB_CHECK(!observed.Pipeline->GetError());
  auto* out = vtkMultiBlockDataSet::SafeDownCast(eigen->GetOutputDataObject(0));
  LB_CHECK(out && out->GetNumberOfBlocks() == 4);
  auto* cloud = vtkPolyData::SafeDownCast(out->GetBlock(0));
  auto* refused = vtkPolyData::SafeDownCast(out->GetBlock(1));
  auto* image = vtkPolyData::SafeDownCast(out->GetBlock(3));
  LB_CHECK(cloud && cloud->GetNumberOfPoints() == 600 &&
    cloud->GetPointData()->GetArray("Eigenvector_001"));
  LB_CHECK(refused && refused->GetNumberOfPoints() == 0);
  LB_CHECK(image && image->GetNumberOfPoints() == 400 &&
    image->GetPointData()->GetArray("Eigenvector_001"));

  vtkNew<vtkLaplaceBeltramiEigenvectors> lone;
  Run(lone, table, observed);
  LB_CHECK(Contains(observed.Filter->GetErrorMessage(), "Cannot take a vtkTable as input"));
  return true;
}
}

int TestLaplaceBeltramiCompositeInput(int, char*[])
{
  bool ok = true;
  for (bool (*test)() : { TestImageBlock, TestUnusableBlock })
  {
    ok = test() && ok;
  }
  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}
