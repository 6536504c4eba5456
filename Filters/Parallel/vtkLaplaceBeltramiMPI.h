// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file vtkLaplaceBeltramiMPI.h
 * @brief The LaplaceBeltrami filters on a cloud distributed over MPI ranks (ParaView's MPI
 * engine: pvbatch, pvserver): ghost points, reductions and the distributed eigensolve (private,
 * not wrapped). vtkLaplaceBeltramiMPIDistribution, the parallel back-end, runs these.
 *
 * A filter's input is distributed when the global controller (vtkMultiProcessController) is an
 * MPI controller with more than one process and more than one rank holds points. Otherwise
 * nothing here communicates and the filter runs serially, exactly as without MPI.
 *
 * On distributed input every rank computes on its own (owned) points, with a layer of ghost
 * points from the other ranks within a width w of its points (per region, see "Ghost reach"
 * below), so that the values on owned points equal those of the serial run on the whole cloud
 * (to round-off):
 * 1. Normals: the rank's points plus ghosts within w_n = 3 r_k (r_k the largest k-th neighbour
 *    distance of the points in reach: the PCA of a point needs its k nearest neighbours, whose
 *    merge and outlier decisions need theirs, and those the k-th distances of their
 *    neighbours). The consistent orientation is then made to agree across the
 *    pieces: every rank compares its normals on the ghost points within w_n of its box with
 *    their owners' (sent by global row), and whole pieces are flipped along a spanning tree of
 *    the pieces from the piece holding the highest point (the seed of the serial orientation).
 *    Centroid orientation instead points every normal away from the whole cloud's centroid, the
 *    ranks' sums of their owned distinct points added in rank order (no agreement needed).
 *    The other filters compute the normals on their own, wider piece (below), which holds w_n:
 *    one exchange and one neighbour structure (PrepareCloud) serve the normals and the filter's
 *    run on the piece (vtkLaplaceBeltramiInternals::PreparedCloud), the ghosts' normals being
 *    their owners'. Only the operator's smoothing, whose width needs the median spacing, builds
 *    the normals' piece first and then the wider one.
 * 2. Cells (areas, boundary flags): the rank's points, with the agreed normals, plus ghosts
 *    within w_c = 2 delta + 3 r_k (delta the largest cell radius, Radius or RadiusFactor times the
 *    largest local spacing: a cell is bounded by neighbours within 2 delta, and their merge and
 *    outlier decisions reach 3 r_k further).
 * 3. The finite-volume operator: w_o = 4 delta + 3 r_k (a row couples p to the points j that
 *    bound its cell, within 2 delta, and the weight l_jp needs j's cell too); with the operator's
 *    Smoothing also the Gaussian's radius 6 sqrt(SmoothingWidthFactor) h (h the median spacing,
 *    a global median over the owned points of all ranks).
 * Global ids order the points on every rank (the input's global-id attribute, else rank offset
 * plus local index), so that a piece sees its points in the serial order; a piece's coordinates
 * are centred on the whole cloud's per-axis median (GlobalMedian, a bisection over the ranks), as
 * the serial run's are, and neighbours equally far come by index (lboNeighbors.h), so that the
 * per-point arrays on owned points are the serial run's bit for bit (measured; the tests allow
 * round-off).
 *
 * The filters built on the eigenbasis (Reconstruction, SpectralFilter, Signatures) take the
 * owned points' rows of the distributed eigensolve (Eigenbasis); their only sums over the whole
 * cloud, the coefficients <f, h_k>_A, are the ranks' partial sums added in rank order
 * (SumOverRanks), and their parameters that follow the spectrum or the spacing use the global
 * eigenvalues and median spacing; the rest is per point.
 *
 * SpectralFilter's Implicit method (ImplicitHeatFlow) solves with the whole cloud's A + t S:
 * the same owned operator rows in global numbering go into a distributed factorization
 * (lboSlepc.h LinearSolver: PETSc, MUMPS's Cholesky, assembled by the one
 * function that assembles the eigensolve's S), factorized once for all steps and components.
 *
 * GeodesicDistance (HeatGeodesics) factorizes A + t S and S + eps A the same way; its gradient and
 * divergence steps read only the operator neighbours of an owned point (within 2 delta, inside
 * w_o), so no wider ghost layer is needed: the heat solution u and then the field X are sent from
 * their owners to the piece's ghosts by global row (GhostValues), and each rank computes both
 * steps on its owned points.
 *
 * Coincident points and detached outliers (lboMerge.h) are decided on each piece, where an owned
 * point's decision is the whole cloud's (its neighbours are all there). The solves run on the
 * whole cloud's distinct points, as in serial: a group of coincident points is one row, held by
 * the rank owning its lowest global id, whether or not the group is split over the ranks. Each
 * rank numbers the groups it holds, the piece's points learn their rows from their owners, and
 * every owned point then takes its distinct point's values (FetchRows) and its share of the
 * area; functions given per point are reduced to the distinct points as share-weighted means
 * (AddToRows). The merge warnings count the whole cloud and come once, from rank 0.
 *
 * Ghost reach (vtkLaplaceBeltramiGhostReach.cxx). Each width above is a sum of hops w(rho), each
 * hop from a point x no longer than r_k(x) (a neighbour) or 2 delta(x) (a cell's bound), rho
 * bounding the r_k of every point a hop starts from. rho need not be the whole cloud's largest:
 * - Regions. A coarse grid (cells of three median r_k) holds per cell the largest r_k bound of its
 *   points over all ranks (each point's r_k among its own rank's points: a subset's k-th
 *   neighbour is no nearer). A cell c asks for the other ranks' points in its box grown by
 *   w = w(rho), rho the largest bound of the cells that meet that grown box: the fixed point,
 *   found by raising rho until no cell within w(rho) has a larger one. Why it suffices: a chain
 *   of hops from an owned point p in c stays within the hops' sum of p; while it has gone no
 *   further than w, each hop starts in a cell meeting the grown box, so it is at most a hop of
 *   rho; so the whole chain, w(rho) = w, stays in the grown box, and the piece holds every point
 *   p's values depend on, as the global width did.
 * - Far points. A point whose r_k (its k-th distinct distance from every rank's 2k nearest points
 *   merged, copies within 1e-6 counted once) exceeds twice the
 *   outlier factor (lboMerge.h) times the median r_k, with no other such point within it, is
 *   an isolated outlier: detached, it has no cell and takes the values of its nearest kept
 *   point. Its own hops are then only to its k nearest neighbours, within r_k of it, and every
 *   chain from it continues from one of those. So it asks for the ball of its r_k (not its
 *   cell's box grown by 3 r_k, which would hold much of the cloud), and about each point received
 *   there that another rank owns, the ball of that point's own width (its cell's, above); the
 *   points it owns have their cells' requests already. The piece then checks what this assumed:
 *   the point detached, with k kept points within its r_k (so its k nearest distinct points and
 *   its nearest kept point are those of the whole cloud, each with all it reaches); a far point
 *   that fails takes its cell's width, and the piece is grown again (GrowPiece). Its normal is
 *   its nearest kept point's as that point's owner has it (the piece may hold that point's
 *   neighbourhood apart from the rest, oriented on its own). The chains of the other points
 *   still count a far point's r_k in any cell they reach, so a far point next to the surface
 *   widens the pieces about it, and only those.
 * Far stray points thus cost their owner a few balls and the other ranks nothing. The widths
 * stay wide where points in reach have a wide r_k: a cluster of far points, or a sparse region,
 * widens the bands of the pieces about it, which may then hold much of the cloud (correct, but
 * the memory is not spread); rank 0 warns then (WarnWideBand).
 *
 * Every rank ends together: before each collective the ranks decide, with one reduction of
 * their status (vtkLaplaceBeltramiCommunicator.h), whether all can go on. A run starts with the
 * checks that one rank alone can fail: the settings valid and the same on every rank, the
 * pieces' point arrays alike (name, type, components), the piece's coordinates finite; then the
 * piece's preparation, its memory check, the factorization and the eigensolve each end with a
 * decision. Any failure on any rank ends the request on every rank with empty outputs, and rank 0
 * prints the one error, naming the rank it came from.
 *
 * The Operator's ExportOperator gives each rank its rows of the whole cloud's S in that global
 * numbering (ExportRows; no solver needed).
 *
 * Not distributed (an error saying so): Skeleton (its contraction and searches run over the
 * whole cloud) and the heat-kernel operator (its default width is a global median and its
 * adaptive widths spread over many neighbour rings). The eigensolve and the linear solves need
 * PETSc/SLEPc in the build.
 */
#ifndef vtkLaplaceBeltramiMPI_h
#define vtkLaplaceBeltramiMPI_h

#include "vtkLaplaceBeltramiDistribution.h"

#include <functional>

/// The parallel back-end's runs, one per method of vtkLaplaceBeltramiDistribution (which says
/// what each answers); on one process, or when no more than one rank holds points, each returns
/// "not distributed" after one reduction (Run, RunEigenvectors, Refuse: false; Eigenbasis,
/// ImplicitHeatFlow, HeatGeodesics: -1), and the back-end gives the serial answer. Eigenbasis,
/// ImplicitHeatFlow and HeatGeodesics return 1 on success and 0 on every rank after one error,
/// printed by rank 0. Eigenbasis: the owned points' rows of the first `count` eigenpairs (the
/// input's Eigenvector_000... and AreaElement when every rank's piece has them, made with the
/// filter's settings, else the distributed eigensolve), `g` the owned points centred on the
/// whole cloud's per-axis median (InputPoints, Center), `output` the owned points with the input
/// passed through and the arrays and records of the serial output; `values` the eigenvalues on
/// every rank, `medianSpacing` the global median spacing. ImplicitHeatFlow: the owned points'
/// functions (`functions`, called on every rank) flowed on the whole cloud's A + t S, one
/// distributed factorization. HeatGeodesics: lbo::HeatDistance on the owned rows, the sources
/// from `sources` on every rank.
namespace vtkLaplaceBeltramiMPI
{
using Geometry = vtkLaplaceBeltramiInternals::Geometry;
using Reach = vtkLaplaceBeltramiDistribution::Reach;
using SerialRequest = vtkLaplaceBeltramiDistribution::SerialRequest;
/// Fills the functions to filter (rows: g's owned points) or says why it cannot.
using PointFunctions = std::function<std::string(Eigen::MatrixXd&)>;
/// Fills the indices of the owned points that are sources or says why it cannot.
using SourcePoints = std::function<std::string(std::vector<long long>&)>;

bool Run(vtkAlgorithm* self, const char* what, Reach reach, vtkInformationVector** inputVector,
  vtkInformationVector* outputVector, const SerialRequest& serial, int& status);
bool RunEigenvectors(vtkLaplaceBeltramiSpectralAlgorithm* self, int pairs,
  vtkInformationVector** inputVector, vtkInformationVector* outputVector, int& status);
int Eigenbasis(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, int count, const char* countName,
  Geometry& g, Eigen::MatrixXd& basis, std::vector<double>& area, Eigen::VectorXd* values,
  double* medianSpacing);
int ImplicitHeatFlow(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, int steps, double timeFactor,
  double& time, Geometry& g, const PointFunctions& functions, Eigen::MatrixXd& f,
  Eigen::MatrixXd& r);
int HeatGeodesics(vtkLaplaceBeltramiOperatorAlgorithm* self, const char* what,
  vtkInformationVector** inputVector, vtkPointSet* output, double timeFactor,
  const SourcePoints& sources, Eigen::VectorXd& distance, double& time);
bool Agree(vtkAlgorithm* self, const char* what, bool ok);
Eigen::MatrixXd SumOverRanks(const Eigen::MatrixXd& local);
bool Refuse(vtkAlgorithm* self, const char* what, vtkInformationVector** inputVector, int& status,
  const char* why);
}

#endif
