// The pair finder over MPI ranks. Every public function runs in phases: local checks and local
// work (no communication), then an agreement on the status (every rank enters it), then the
// exchanges, so that a failure on one rank never leaves another waiting in a collective.
#include "bgrid/bgrid_mpi.h"

#include "bgrid_mpi_internal.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <new>
#include <numeric>
#include <string>
#include <vector>

namespace {

// A failed MPI call: it cannot be agreed on (the communicator may be unusable), so the API
// boundary turns it into BGRID_ERROR_MPI on the rank that saw it.
struct MpiFailure {
  int code;
};

void check(int rc) {
  if (rc != MPI_SUCCESS) throw MpiFailure{rc};
}

template <class T>
MPI_Datatype mpi_type();
template <>
MPI_Datatype mpi_type<double>() {
  return MPI_DOUBLE;
}
template <>
MPI_Datatype mpi_type<int>() {
  return MPI_INT;
}

// The outcome of a phase on this rank: a status and its message (already naming the rank).
struct Outcome {
  int status = BGRID_OK;
  std::string message;
};

const char* const kNullFinder = "the distributed finder is NULL";
constexpr int kMessageBytes = 512;

std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));
std::string format(const char* fmt, ...) {
  char buffer[kMessageBytes];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return buffer;
}

const char* axis_problem(double v) {
  return std::isnan(v) ? "NaN" : (v > 0 ? "+Inf" : "-Inf");
}

double scale_of(int skf) {
  return skf == 1 ? 2.0 : 3.0;
}

}  // namespace

// The geometry of partition and halo, kept apart from the communication so that it can be run
// for many ranks in one process (bgrid_mpi_internal.hpp).
namespace bgrid_mpi_internal {

void bisect(int dim, const std::vector<double>& x, std::vector<int>& order, int lo, int hi, int r0,
            int p, std::vector<int>& owner) {
  if (p == 1 || hi - lo == 0) {
    for (int k = lo; k < hi; ++k) owner[order[k]] = r0;
    return;
  }
  int axis = 0;
  double widest = -1;
  for (int d = 0; d < dim; ++d) {
    double a = x[static_cast<std::size_t>(order[lo]) * dim + d], b = a;
    for (int k = lo + 1; k < hi; ++k) {
      double v = x[static_cast<std::size_t>(order[k]) * dim + d];
      a = std::min(a, v);
      b = std::max(b, v);
    }
    if (b - a > widest) {
      widest = b - a;
      axis = d;
    }
  }
  // Ties along the axis are broken by global id, so the split depends on the set only.
  std::sort(order.begin() + lo, order.begin() + hi, [&](int u, int v) {
    double xu = x[static_cast<std::size_t>(u) * dim + axis];
    double xv = x[static_cast<std::size_t>(v) * dim + axis];
    return xu < xv || (xu == xv && u < v);
  });
  int pl = p / 2;
  int mid = lo + static_cast<int>(static_cast<long long>(hi - lo) * pl / p);
  bisect(dim, x, order, lo, mid, r0, pl, owner);
  bisect(dim, x, order, mid, hi, r0 + pl, p - pl, owner);
}

void bounding_box(int dim, int n, const double* x, double box[7]) {
  box[0] = n > 0 ? 1.0 : 0.0;
  for (int k = 1; k < 7; ++k) box[k] = 0;
  for (int d = 0; d < dim && n > 0; ++d) {
    double a = x[d], b = a;
    for (int i = 1; i < n; ++i) {
      a = std::min(a, x[static_cast<std::size_t>(i) * dim + d]);
      b = std::max(b, x[static_cast<std::size_t>(i) * dim + d]);
    }
    box[1 + d] = a;
    box[4 + d] = b;
  }
}

// The distance to a box never exceeds (in floating point too: every step is monotone) the
// distance to any particle in it; the relative margin covers the rounding of the reach.
void select_ghosts(int dim, int n, const double* x, const double* h, bool uniform_h, double hmax,
                   int skf, int rank, int size, const double* boxes, std::vector<int>& send_counts,
                   std::vector<int>& send_index) {
  const double scale = scale_of(skf);
  send_counts.assign(size, 0);
  for (int r = 0; r < size; ++r) {
    const double* b = &boxes[static_cast<std::size_t>(r) * 7];
    if (r == rank || b[0] == 0) continue;
    for (int i = 0; i < n; ++i) {
      double r2 = 0;
      for (int d = 0; d < dim; ++d) {
        double v = x[static_cast<std::size_t>(i) * dim + d];
        double gap = v < b[1 + d] ? b[1 + d] - v : (v > b[4 + d] ? v - b[4 + d] : 0.0);
        r2 += gap * gap;
      }
      double hj = uniform_h ? h[0] : h[i];
      double reach = scale * (hj + hmax) / 2 * (1 + 1e-12);
      if (std::sqrt(r2) < reach) {
        send_index.push_back(i);
        ++send_counts[r];
      }
    }
  }
}

}  // namespace bgrid_mpi_internal

struct bgrid_mpi_finder {
  MPI_Comm comm = MPI_COMM_NULL;
  int rank = 0;
  int size = 1;
  std::string error;

  // Migration plan of the last partition: old local indices grouped by destination rank (in
  // local order), the counts per rank, and where each received particle goes in the new order.
  bool have_plan = false;
  int plan_old_n = 0;
  int plan_new_n = 0;
  std::vector<int> mig_send_order, mig_send_counts, mig_recv_counts, mig_recv_to_new;

  // Ghost plan of the last halo: local indices sent to each rank, and the ghost slot (0-based,
  // after the locals) of each received particle.
  bool have_halo = false;
  int halo_n = 0;
  int halo_nghost = 0;
  std::vector<int> halo_send_index, halo_send_counts, halo_recv_counts, halo_recv_to_ghost;

  bgrid_finder* serial = nullptr;
  // Work buffers of find, reused from call to call.
  std::vector<int> perm, pi, pj, countiac, kept;
  std::vector<double> xp, hp, w, dwdx;

  // The status agreed on by every rank: the lowest failing rank's, with its message. A capacity
  // shortfall counts only when no rank has another error: bad input is what the caller must
  // fix first, and a retry with larger arrays would only fail again.
  int agree(const Outcome& local) {
    int mine = local.status == BGRID_OK                        ? 2 * size
               : local.status == BGRID_ERROR_CAPACITY_EXCEEDED ? size + rank
                                                               : rank;
    int first = 2 * size;
    check(MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm));
    if (first == 2 * size) {
      error.clear();
      return BGRID_OK;
    }
    first %= size;
    struct {
      int status;
      char text[kMessageBytes];
    } packet{};
    if (rank == first) {
      packet.status = local.status;
      std::snprintf(packet.text, sizeof packet.text, "%s", local.message.c_str());
    }
    check(MPI_Bcast(&packet, static_cast<int>(sizeof packet), MPI_BYTE, first, comm));
    packet.text[kMessageBytes - 1] = '\0';
    error = packet.text;
    return packet.status;
  }

  Outcome fail(int status, const std::string& what) const {
    Outcome o;
    o.status = status;
    o.message = format("rank %d: %s", rank, what.c_str());
    return o;
  }

  // Gathers one int per rank, and reports the first rank whose value differs from rank 0's.
  Outcome same_everywhere(int value, const char* name, std::vector<int>* all_out = nullptr) {
    std::vector<int> all(size);
    check(MPI_Allgather(&value, 1, MPI_INT, all.data(), 1, MPI_INT, comm));
    Outcome o;
    for (int r = 1; r < size; ++r) {
      if (all[r] != all[0]) {
        if (r == rank) {
          o = fail(BGRID_ERROR_INVALID_ARGUMENT,
                   format("%s = %d differs from rank 0's %s = %d", name, all[r], name, all[0]));
        }
        break;
      }
    }
    if (all_out != nullptr) *all_out = all;
    return o;
  }

  long long global_sum(long long v) {
    long long s = 0;
    check(MPI_Allreduce(&v, &s, 1, MPI_LONG_LONG, MPI_SUM, comm));
    return s;
  }
};

namespace {

std::vector<int> displacements(const std::vector<int>& counts, int scale = 1) {
  std::vector<int> d(counts.size() + 1, 0);
  for (std::size_t r = 0; r < counts.size(); ++r) d[r + 1] = d[r] + counts[r] * scale;
  return d;
}

std::vector<int> scaled(const std::vector<int>& counts, int scale) {
  std::vector<int> s(counts);
  for (int& c : s) c *= scale;
  return s;
}

// Runs body, turning exceptions into statuses. An exception here means this rank cannot go on
// with the protocol; bad_alloc is raised only in the local phases, before an agreement.
template <class Body>
int guarded(bgrid_mpi_finder* f, Body body) {
  if (f == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  try {
    return body();
  } catch (const MpiFailure& e) {
    char text[MPI_MAX_ERROR_STRING] = "";
    int length = 0;
    MPI_Error_string(e.code, text, &length);
    f->error = format("rank %d: an MPI call failed: %s", f->rank, text);
    return BGRID_ERROR_MPI;
  } catch (const std::bad_alloc&) {
    f->error = format("rank %d: out of memory", f->rank);
    return BGRID_ERROR_OUT_OF_MEMORY;
  } catch (...) {
    f->error = format("rank %d: unexpected internal failure", f->rank);
    return BGRID_ERROR_INTERNAL;
  }
}

// Runs a local phase whose allocation may fail, then agrees on its outcome.
template <class Phase>
int local_then_agree(bgrid_mpi_finder* f, Phase phase) {
  Outcome o;
  try {
    o = phase();
  } catch (const std::bad_alloc&) {
    o = f->fail(BGRID_ERROR_OUT_OF_MEMORY, "out of memory");
  }
  return f->agree(o);
}

Outcome check_coordinates(const bgrid_mpi_finder* f, int dim, int n, const double* x,
                          const int* gid) {
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < dim; ++d) {
      double v = x[static_cast<long long>(i) * dim + d];
      if (!std::isfinite(v)) {
        return f->fail(BGRID_ERROR_NONFINITE_COORDINATE,
                       format("global id %d (local particle %d): x(%d) is %s", gid[i], i + 1, d + 1,
                              axis_problem(v)));
      }
    }
  }
  return {};
}

Outcome check_ids_in_range(const bgrid_mpi_finder* f, int n, const int* gid, long long nglobal) {
  for (int i = 0; i < n; ++i) {
    if (gid[i] < 1 || gid[i] > nglobal) {
      return f->fail(
          BGRID_ERROR_INVALID_ARGUMENT,
          format("local particle %d: global id %d is out of 1..%lld (N, the particle count over "
                 "all ranks: a particle is missing, or its id is wrong)",
                 i + 1, gid[i], nglobal));
    }
  }
  return {};
}

Outcome check_h(const bgrid_mpi_finder* f, int nh, const double* h, const int* gid) {
  for (int i = 0; i < nh; ++i) {
    if (!(std::isfinite(h[i]) && h[i] > 0)) {
      if (nh == 1) {
        return f->fail(BGRID_ERROR_INVALID_SMOOTHING_LENGTH,
                       format("h = %g is not a positive finite number", h[i]));
      }
      return f->fail(BGRID_ERROR_INVALID_SMOOTHING_LENGTH,
                     format("global id %d (local particle %d): h = %g is not a positive finite "
                            "number",
                            gid[i], i + 1, h[i]));
    }
  }
  return {};
}

template <class T>
int migrate(bgrid_mpi_finder* f, int ncomp, const T* in, int max_out, T* out) {
  return guarded(f, [&]() -> int {
    int st = local_then_agree(f, [&]() -> Outcome {
      if (!f->have_plan) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "no partition yet");
      if (ncomp < 1) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("ncomp = %d", ncomp));
      if (max_out < f->plan_new_n) {
        return f->fail(
            BGRID_ERROR_INVALID_ARGUMENT,
            format("max_out = %d is below the new particle count %d", max_out, f->plan_new_n));
      }
      if ((in == nullptr && f->plan_old_n > 0) || (out == nullptr && f->plan_new_n > 0)) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "in or out is NULL");
      }
      return {};
    });
    if (st != BGRID_OK) return st;
    st = f->agree(f->same_everywhere(ncomp, "ncomp"));
    if (st != BGRID_OK) return st;
    // Packed before anything is written, so that out may be in.
    std::vector<T> send(static_cast<std::size_t>(f->plan_old_n) * ncomp);
    std::vector<T> recv(static_cast<std::size_t>(f->plan_new_n) * ncomp);
    for (std::size_t k = 0; k < f->mig_send_order.size(); ++k) {
      std::memcpy(&send[k * ncomp], &in[static_cast<std::size_t>(f->mig_send_order[k]) * ncomp],
                  sizeof(T) * ncomp);
    }
    std::vector<int> sc = scaled(f->mig_send_counts, ncomp), rc = scaled(f->mig_recv_counts, ncomp);
    std::vector<int> sd = displacements(sc), rd = displacements(rc);
    check(MPI_Alltoallv(send.data(), sc.data(), sd.data(), mpi_type<T>(), recv.data(), rc.data(),
                        rd.data(), mpi_type<T>(), f->comm));
    for (std::size_t k = 0; k < f->mig_recv_to_new.size(); ++k) {
      std::memcpy(&out[static_cast<std::size_t>(f->mig_recv_to_new[k]) * ncomp], &recv[k * ncomp],
                  sizeof(T) * ncomp);
    }
    return BGRID_OK;
  });
}

template <class T>
int update_ghosts(bgrid_mpi_finder* f, int ncomp, T* field) {
  return guarded(f, [&]() -> int {
    int st = local_then_agree(f, [&]() -> Outcome {
      if (!f->have_halo) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "no halo yet");
      if (ncomp < 1) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("ncomp = %d", ncomp));
      if (field == nullptr && f->halo_n + f->halo_nghost > 0) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "field is NULL");
      }
      return {};
    });
    if (st != BGRID_OK) return st;
    st = f->agree(f->same_everywhere(ncomp, "ncomp"));
    if (st != BGRID_OK) return st;
    std::vector<T> send(f->halo_send_index.size() * ncomp);
    std::vector<T> recv(static_cast<std::size_t>(f->halo_nghost) * ncomp);
    for (std::size_t k = 0; k < f->halo_send_index.size(); ++k) {
      std::memcpy(&send[k * ncomp], &field[static_cast<std::size_t>(f->halo_send_index[k]) * ncomp],
                  sizeof(T) * ncomp);
    }
    std::vector<int> sc = scaled(f->halo_send_counts, ncomp),
                     rc = scaled(f->halo_recv_counts, ncomp);
    std::vector<int> sd = displacements(sc), rd = displacements(rc);
    check(MPI_Alltoallv(send.data(), sc.data(), sd.data(), mpi_type<T>(), recv.data(), rc.data(),
                        rd.data(), mpi_type<T>(), f->comm));
    for (std::size_t k = 0; k < f->halo_recv_to_ghost.size(); ++k) {
      std::memcpy(&field[(static_cast<std::size_t>(f->halo_n) + f->halo_recv_to_ghost[k]) * ncomp],
                  &recv[k * ncomp], sizeof(T) * ncomp);
    }
    return BGRID_OK;
  });
}

template <class T>
int gather(bgrid_mpi_finder* f, int n, const int* gid, int ncomp, const T* field, T* out) {
  return guarded(f, [&]() -> int {
    int st = local_then_agree(f, [&]() -> Outcome {
      if (n < 0) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("n = %d", n));
      if (ncomp < 1) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("ncomp = %d", ncomp));
      if (n > 0 && (gid == nullptr || field == nullptr)) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "gid or field is NULL");
      }
      return {};
    });
    if (st != BGRID_OK) return st;
    st = f->agree(f->same_everywhere(ncomp, "ncomp"));
    if (st != BGRID_OK) return st;
    long long total = f->global_sum(n);
    st = local_then_agree(f, [&]() -> Outcome {
      if (total > INT_MAX / ncomp) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("%lld particles is too many", total));
      }
      if (f->rank == 0 && out == nullptr && total > 0) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "out is NULL on rank 0");
      }
      return check_ids_in_range(f, n, gid, total);
    });
    if (st != BGRID_OK) return st;
    std::vector<int> counts(f->size);
    check(MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, f->comm));
    std::vector<int> all_gid, cd = displacements(counts), fd = displacements(counts, ncomp);
    std::vector<T> all_field;
    std::vector<int> fc = scaled(counts, ncomp);
    if (f->rank == 0) {
      all_gid.resize(static_cast<std::size_t>(total));
      all_field.resize(static_cast<std::size_t>(total) * ncomp);
    }
    check(MPI_Gatherv(gid, n, MPI_INT, all_gid.data(), counts.data(), cd.data(), MPI_INT, 0,
                      f->comm));
    check(MPI_Gatherv(field, n * ncomp, mpi_type<T>(), all_field.data(), fc.data(), fd.data(),
                      mpi_type<T>(), 0, f->comm));
    Outcome o;
    if (f->rank == 0) {
      // Checked whole before out is touched.
      std::vector<int> holder(static_cast<std::size_t>(total), -1);
      for (int r = 0; r < f->size && o.status == BGRID_OK; ++r) {
        for (int k = cd[r]; k < cd[r + 1]; ++k) {
          int g = all_gid[k];
          if (holder[g - 1] >= 0) {
            o.status = BGRID_ERROR_INVALID_ARGUMENT;
            o.message =
                format("rank %d: global id %d is repeated (also on rank %d)", r, g, holder[g - 1]);
            break;
          }
          holder[g - 1] = r;
        }
      }
      for (long long g = 0; g < total && o.status == BGRID_OK; ++g) {
        if (holder[g] < 0) {
          o.status = BGRID_ERROR_INVALID_ARGUMENT;
          o.message = format("rank 0: global id %lld is missing: no rank holds it", g + 1);
        }
      }
      if (o.status == BGRID_OK) {
        for (long long k = 0; k < total; ++k) {
          std::memcpy(&out[static_cast<std::size_t>(all_gid[k] - 1) * ncomp],
                      &all_field[static_cast<std::size_t>(k) * ncomp], sizeof(T) * ncomp);
        }
      }
    }
    return f->agree(o);
  });
}

}  // namespace

extern "C" {

const char* bgrid_mpi_status_name(int status) {
  return status == BGRID_ERROR_MPI ? "MPI error" : bgrid_status_name(status);
}

int bgrid_mpi_create(MPI_Comm comm, bgrid_mpi_finder** out) {
  if (out == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  *out = nullptr;
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised || comm == MPI_COMM_NULL) return BGRID_ERROR_INVALID_ARGUMENT;
  bgrid_mpi_finder* f = nullptr;
  try {
    f = new bgrid_mpi_finder;
  } catch (...) {
    return BGRID_ERROR_OUT_OF_MEMORY;
  }
  if (MPI_Comm_dup(comm, &f->comm) != MPI_SUCCESS) {
    delete f;
    return BGRID_ERROR_MPI;
  }
  // Failures come back as codes, so that the API can report them instead of aborting.
  MPI_Comm_set_errhandler(f->comm, MPI_ERRORS_RETURN);
  MPI_Comm_rank(f->comm, &f->rank);
  MPI_Comm_size(f->comm, &f->size);
  int st = bgrid_create(&f->serial);
  // Every rank must succeed for the finder to be usable.
  int worst = 0;
  if (MPI_Allreduce(&st, &worst, 1, MPI_INT, MPI_MAX, f->comm) != MPI_SUCCESS)
    worst = BGRID_ERROR_MPI;
  if (worst != BGRID_OK) {
    bgrid_destroy(f->serial);
    MPI_Comm_free(&f->comm);
    delete f;
    return worst;
  }
  *out = f;
  return BGRID_OK;
}

int bgrid_mpi_create_f(int fortran_comm, bgrid_mpi_finder** out) {
  return bgrid_mpi_create(MPI_Comm_f2c(static_cast<MPI_Fint>(fortran_comm)), out);
}

void bgrid_mpi_destroy(bgrid_mpi_finder* finder) {
  if (finder == nullptr) return;
  bgrid_destroy(finder->serial);
  int finalized = 0;
  MPI_Finalized(&finalized);
  if (!finalized) MPI_Comm_free(&finder->comm);
  delete finder;
}

const char* bgrid_mpi_last_error(const bgrid_mpi_finder* finder) {
  if (finder == nullptr) return kNullFinder;
  return finder->error.c_str();
}

int bgrid_mpi_rank(const bgrid_mpi_finder* finder, int* rank, int* size) {
  if (finder == nullptr) return BGRID_ERROR_INVALID_ARGUMENT;
  if (rank != nullptr) *rank = finder->rank;
  if (size != nullptr) *size = finder->size;
  return BGRID_OK;
}

int bgrid_mpi_partition(bgrid_mpi_finder* f, int dim, int n, const double* x, const int* gid,
                        int* n_new) {
  return guarded(f, [&]() -> int {
    int st = local_then_agree(f, [&]() -> Outcome {
      if (dim < 1 || dim > 3) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("dim = %d", dim));
      if (n < 0) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("n = %d", n));
      if (n_new == nullptr || (n > 0 && (x == nullptr || gid == nullptr))) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "x, gid or n_new is NULL");
      }
      return {};
    });
    if (st != BGRID_OK) return st;
    st = f->agree(f->same_everywhere(dim, "dim"));
    if (st != BGRID_OK) return st;
    long long total = f->global_sum(n);
    st = local_then_agree(f, [&]() -> Outcome {
      if (total * dim > INT_MAX) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("%lld particles is too many", total));
      }
      Outcome o = check_ids_in_range(f, n, gid, total);
      if (o.status != BGRID_OK) return o;
      return check_coordinates(f, dim, n, x, gid);
    });
    if (st != BGRID_OK) return st;

    const int P = f->size;
    const int N = static_cast<int>(total);
    std::vector<int> counts(P);
    check(MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, f->comm));
    std::vector<int> cd = displacements(counts), xd = displacements(counts, dim);
    std::vector<int> xc = scaled(counts, dim);
    std::vector<int> all_gid(N);
    std::vector<double> all_x(static_cast<std::size_t>(N) * dim);
    check(MPI_Allgatherv(gid, n, MPI_INT, all_gid.data(), counts.data(), cd.data(), MPI_INT,
                         f->comm));
    check(MPI_Allgatherv(x, n * dim, MPI_DOUBLE, all_x.data(), xc.data(), xd.data(), MPI_DOUBLE,
                         f->comm));

    // Every rank sees the same data, so every rank finds the same fault; the rank that holds it
    // reports it (a missing id, held by none, is reported by rank 0).
    std::vector<int> holder(N, -1);
    std::vector<double> by_gid(static_cast<std::size_t>(N) * dim);
    Outcome o;
    bool bad = false;
    for (int r = 0; r < P && !bad; ++r) {
      for (int k = cd[r]; k < cd[r + 1]; ++k) {
        int g = all_gid[k];
        if (holder[g - 1] >= 0) {
          if (r == f->rank) {
            o = f->fail(BGRID_ERROR_INVALID_ARGUMENT,
                        format("global id %d (local particle %d) is repeated (also on rank %d)", g,
                               k - cd[r] + 1, holder[g - 1]));
          }
          bad = true;
          break;
        }
        holder[g - 1] = r;
        std::memcpy(&by_gid[static_cast<std::size_t>(g - 1) * dim],
                    &all_x[static_cast<std::size_t>(k) * dim], sizeof(double) * dim);
      }
    }
    // With every id in 1..N and none repeated, none can be missing; kept as a guard.
    for (int g = 0; g < N && !bad; ++g) {
      if (holder[g] < 0) {
        if (f->rank == 0) {
          o = f->fail(BGRID_ERROR_INVALID_ARGUMENT,
                      format("global id %d is missing: no rank holds it (N = %d)", g + 1, N));
        }
        bad = true;
      }
    }
    st = f->agree(o);
    if (st != BGRID_OK) return st;

    std::vector<int> order(N), owner(N);
    std::iota(order.begin(), order.end(), 0);
    bgrid_mpi_internal::bisect(dim, by_gid, order, 0, N, 0, P, owner);

    std::vector<int> send_counts(P, 0), recv_counts(P, 0), send_order;
    send_order.reserve(n);
    for (int r = 0; r < P; ++r) {
      for (int i = 0; i < n; ++i) {
        if (owner[gid[i] - 1] == r) send_order.push_back(i);
      }
    }
    for (int i = 0; i < n; ++i) ++send_counts[owner[gid[i] - 1]];
    // The new local index of each of this rank's global ids: their rank in increasing order.
    std::vector<int> new_index(N, -1);
    int mine = 0;
    for (int g = 0; g < N; ++g) {
      if (owner[g] == f->rank) new_index[g] = mine++;
    }
    // Received in the order of the senders' send_order: by sender rank, then sender's index.
    std::vector<int> recv_to_new;
    recv_to_new.reserve(mine);
    for (int s = 0; s < P; ++s) {
      for (int k = cd[s]; k < cd[s + 1]; ++k) {
        int g = all_gid[k];
        if (owner[g - 1] == f->rank) {
          recv_to_new.push_back(new_index[g - 1]);
          ++recv_counts[s];
        }
      }
    }
    f->mig_send_order.swap(send_order);
    f->mig_send_counts.swap(send_counts);
    f->mig_recv_counts.swap(recv_counts);
    f->mig_recv_to_new.swap(recv_to_new);
    f->plan_old_n = n;
    f->plan_new_n = mine;
    f->have_plan = true;
    *n_new = mine;
    return BGRID_OK;
  });
}

int bgrid_mpi_migrate_double(bgrid_mpi_finder* finder, int ncomp, const double* in, int max_out,
                             double* out) {
  return migrate(finder, ncomp, in, max_out, out);
}

int bgrid_mpi_migrate_int(bgrid_mpi_finder* finder, int ncomp, const int* in, int max_out,
                          int* out) {
  return migrate(finder, ncomp, in, max_out, out);
}

int bgrid_mpi_halo(bgrid_mpi_finder* f, int dim, int n, int maxn, double* x, int* gid, int nh,
                   double* h, int skf, int* nghost) {
  return guarded(f, [&]() -> int {
    // The h form: 0 one h for all, 1 one per particle, -1 either (n == 1 with nh == 1).
    int form = -2;
    int st = local_then_agree(f, [&]() -> Outcome {
      if (dim < 1 || dim > 3) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("dim = %d", dim));
      if (skf < 1 || skf > 3) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("skf = %d", skf));
      if (n < 0 || maxn < n) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("n = %d, maxn = %d", n, maxn));
      }
      if (n == 1 && nh == 1) {
        form = -1;
      } else if (nh == 1) {
        form = 0;
      } else if (nh == n) {
        form = 1;
      } else {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT,
                       format("nh = %d is neither 1 nor n = %d", nh, n));
      }
      if (nghost == nullptr || (maxn > 0 && (x == nullptr || gid == nullptr)) ||
          (form != 1 && h == nullptr) || (form == 1 && maxn > 0 && h == nullptr)) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "x, gid, h or nghost is NULL");
      }
      return {};
    });
    if (st != BGRID_OK) return st;
    st = f->agree(f->same_everywhere(dim, "dim"));
    if (st != BGRID_OK) return st;
    st = f->agree(f->same_everywhere(skf, "skf"));
    if (st != BGRID_OK) return st;
    std::vector<int> forms;
    f->same_everywhere(form, "h form", &forms);
    int uniform = -1;
    Outcome o;
    for (int r = 0; r < f->size; ++r) {
      if (forms[r] < 0) continue;
      if (uniform < 0) {
        uniform = forms[r] == 0 ? 1 : 0;
      } else if ((forms[r] == 0) != (uniform == 1)) {
        if (r == f->rank) {
          o = f->fail(BGRID_ERROR_INVALID_ARGUMENT,
                      format("nh = %d: %s, while a lower rank has %s", nh,
                             forms[r] == 0 ? "one h for all" : "one h per particle",
                             forms[r] == 0 ? "one h per particle" : "one h for all"));
        }
        break;
      }
    }
    // Every rank with one particle and nh = 1: one h for all if the h are equal (the results are
    // the same either way, since (h + h) / 2 == h), else one per particle.
    const bool every_rank_either = uniform < 0;
    if (uniform < 0) uniform = 1;
    st = f->agree(o);
    if (st != BGRID_OK) return st;
    if (uniform == 1) {
      std::vector<double> all(f->size);
      check(MPI_Allgather(h, 1, MPI_DOUBLE, all.data(), 1, MPI_DOUBLE, f->comm));
      Outcome ho;
      for (int r = 1; r < f->size; ++r) {
        if (std::memcmp(&all[r], &all[0], sizeof(double)) != 0) {
          if (every_rank_either) {
            uniform = 0;
          } else if (r == f->rank) {
            ho = f->fail(BGRID_ERROR_INVALID_SMOOTHING_LENGTH,
                         format("h = %.17g differs from rank 0's h = %.17g", all[r], all[0]));
          }
          break;
        }
      }
      st = f->agree(ho);
      if (st != BGRID_OK) return st;
    }
    long long total = f->global_sum(n);
    st = local_then_agree(f, [&]() -> Outcome {
      Outcome lo = check_ids_in_range(f, n, gid, total);
      if (lo.status != BGRID_OK) return lo;
      lo = check_coordinates(f, dim, n, x, gid);
      if (lo.status != BGRID_OK) return lo;
      return check_h(f, uniform == 1 ? 1 : n, h, gid);
    });
    if (st != BGRID_OK) return st;

    double hmax_local = 0;
    if (uniform == 1) {
      hmax_local = h[0];
    } else {
      for (int i = 0; i < n; ++i) hmax_local = std::max(hmax_local, h[i]);
    }
    double hmax = 0;
    check(MPI_Allreduce(&hmax_local, &hmax, 1, MPI_DOUBLE, MPI_MAX, f->comm));
    // Bounding boxes: {has particles, lo(3), hi(3)} per rank.
    double box[7];
    bgrid_mpi_internal::bounding_box(dim, n, x, box);
    const int P = f->size;
    std::vector<double> boxes(static_cast<std::size_t>(P) * 7);
    check(MPI_Allgather(box, 7, MPI_DOUBLE, boxes.data(), 7, MPI_DOUBLE, f->comm));

    std::vector<int> send_counts, send_index;
    bgrid_mpi_internal::select_ghosts(dim, n, x, h, uniform == 1, hmax, skf, f->rank, P,
                                      boxes.data(), send_counts, send_index);
    std::vector<int> recv_counts(P);
    check(MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, f->comm));
    long long required = 0;
    for (int c : recv_counts) required += c;
    Outcome co;
    if (n + required > maxn) {
      co = f->fail(BGRID_ERROR_CAPACITY_EXCEEDED,
                   format("%lld ghosts do not fit: n + nghost = %lld > maxn = %d", required,
                          n + required, maxn));
    }
    *nghost = required > INT_MAX ? INT_MAX : static_cast<int>(required);
    st = f->agree(co);
    if (st != BGRID_OK) return st;
    const int ng = static_cast<int>(required);

    std::vector<int> sd = displacements(send_counts), rd = displacements(recv_counts);
    std::vector<int> send_gid(send_index.size()), recv_gid(ng);
    std::vector<double> send_x(send_index.size() * dim), recv_x(static_cast<std::size_t>(ng) * dim);
    std::vector<double> send_h(send_index.size()), recv_h(ng);
    for (std::size_t k = 0; k < send_index.size(); ++k) {
      int i = send_index[k];
      send_gid[k] = gid[i];
      std::memcpy(&send_x[k * dim], &x[static_cast<std::size_t>(i) * dim], sizeof(double) * dim);
      send_h[k] = uniform == 1 ? h[0] : h[i];
    }
    check(MPI_Alltoallv(send_gid.data(), send_counts.data(), sd.data(), MPI_INT, recv_gid.data(),
                        recv_counts.data(), rd.data(), MPI_INT, f->comm));
    std::vector<int> sxc = scaled(send_counts, dim), rxc = scaled(recv_counts, dim);
    std::vector<int> sxd = displacements(sxc), rxd = displacements(rxc);
    check(MPI_Alltoallv(send_x.data(), sxc.data(), sxd.data(), MPI_DOUBLE, recv_x.data(),
                        rxc.data(), rxd.data(), MPI_DOUBLE, f->comm));
    if (uniform == 0) {
      check(MPI_Alltoallv(send_h.data(), send_counts.data(), sd.data(), MPI_DOUBLE, recv_h.data(),
                          recv_counts.data(), rd.data(), MPI_DOUBLE, f->comm));
    }
    // Ghosts in increasing global-id order.
    std::vector<int> by_gid(ng);
    std::iota(by_gid.begin(), by_gid.end(), 0);
    std::sort(by_gid.begin(), by_gid.end(),
              [&](int a, int b) { return recv_gid[a] < recv_gid[b]; });
    std::vector<int> recv_to_ghost(ng);
    for (int k = 0; k < ng; ++k) {
      int pos = by_gid[k];
      recv_to_ghost[pos] = k;
      std::size_t slot = static_cast<std::size_t>(n) + k;
      gid[slot] = recv_gid[pos];
      std::memcpy(&x[slot * dim], &recv_x[static_cast<std::size_t>(pos) * dim],
                  sizeof(double) * dim);
      if (uniform == 0) h[slot] = recv_h[pos];
    }
    f->halo_send_index.swap(send_index);
    f->halo_send_counts.swap(send_counts);
    f->halo_recv_counts.swap(recv_counts);
    f->halo_recv_to_ghost.swap(recv_to_ghost);
    f->halo_n = n;
    f->halo_nghost = ng;
    f->have_halo = true;
    return BGRID_OK;
  });
}

int bgrid_mpi_find(bgrid_mpi_finder* f, int dim, int n, int nghost, const double* x, const int* gid,
                   int nh, const double* h, int skf, int max_interaction, int* niac, int* pair_i,
                   int* pair_j, double* w, double* dwdx, int* countiac) {
  return guarded(f, [&]() -> int {
    long long nkept = 0;
    int st = local_then_agree(f, [&]() -> Outcome {
      if (dim < 1 || dim > 3) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("dim = %d", dim));
      if (skf < 1 || skf > 3) return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("skf = %d", skf));
      if (n < 0 || nghost < 0 || static_cast<long long>(n) + nghost > INT_MAX) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, format("n = %d, nghost = %d", n, nghost));
      }
      const int m = n + nghost;
      if (nh != 1 && nh != m) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT,
                       format("nh = %d is neither 1 nor n + nghost = %d", nh, m));
      }
      if (max_interaction < 0) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT,
                       format("max_interaction = %d", max_interaction));
      }
      if (niac == nullptr || (h == nullptr && nh > 0) ||
          (m > 0 && (x == nullptr || gid == nullptr || countiac == nullptr)) ||
          (max_interaction > 0 &&
           (pair_i == nullptr || pair_j == nullptr || w == nullptr || dwdx == nullptr))) {
        return f->fail(BGRID_ERROR_INVALID_ARGUMENT, "a required pointer is NULL");
      }
      Outcome o = check_coordinates(f, dim, m, x, gid);
      if (o.status != BGRID_OK) return o;
      o = check_h(f, nh, h, gid);
      if (o.status != BGRID_OK) return o;
      // The particles in global-id order: then the serial finder's index order is the
      // one-process order, and so are its pair order and its dx = x_i - x_j.
      f->perm.resize(m);
      std::iota(f->perm.begin(), f->perm.end(), 0);
      std::sort(f->perm.begin(), f->perm.end(), [&](int a, int b) { return gid[a] < gid[b]; });
      for (int k = 1; k < m; ++k) {
        if (gid[f->perm[k]] == gid[f->perm[k - 1]]) {
          int a = std::min(f->perm[k], f->perm[k - 1]), b = std::max(f->perm[k], f->perm[k - 1]);
          return f->fail(
              BGRID_ERROR_INVALID_ARGUMENT,
              format("global id %d is held twice, by particles %d and %d", gid[a], a + 1, b + 1));
        }
      }
      f->xp.resize(static_cast<std::size_t>(m) * dim);
      f->hp.resize(nh);
      for (int k = 0; k < m; ++k) {
        std::memcpy(&f->xp[static_cast<std::size_t>(k) * dim],
                    &x[static_cast<std::size_t>(f->perm[k]) * dim], sizeof(double) * dim);
      }
      if (nh == 1) {
        f->hp[0] = h[0];
      } else {
        for (int k = 0; k < m; ++k) f->hp[k] = h[f->perm[k]];
      }
      f->countiac.resize(m);
      int found = 0;
      if (f->pi.empty()) {
        std::size_t guess = static_cast<std::size_t>(m) * 8 + 1;
        f->pi.resize(guess);
        f->pj.resize(guess);
        f->w.resize(guess);
        f->dwdx.resize(guess * dim);
      }
      f->dwdx.resize(f->pi.size() * dim);
      // A rank without particles has no pairs (and may pass nh = 0).
      for (; m > 0;) {
        int cap = static_cast<int>(std::min<std::size_t>(f->pi.size(), INT_MAX));
        int rc =
            bgrid_find(f->serial, dim, m, f->xp.data(), nh, f->hp.data(), skf, cap, &found,
                       f->pi.data(), f->pj.data(), f->w.data(), f->dwdx.data(), f->countiac.data());
        if (rc == BGRID_OK) break;
        if (rc != BGRID_ERROR_CAPACITY_EXCEEDED || bgrid_required_pairs(f->serial) > INT_MAX) {
          return f->fail(rc, format("the serial finder failed: %s", bgrid_last_error(f->serial)));
        }
        std::size_t need = static_cast<std::size_t>(bgrid_required_pairs(f->serial));
        f->pi.resize(need);
        f->pj.resize(need);
        f->w.resize(need);
        f->dwdx.resize(need * dim);
      }
      // Ghost-ghost pairs are another rank's; the others keep their order.
      f->kept.clear();
      for (int k = 0; k < found; ++k) {
        if (f->perm[f->pi[k] - 1] < n || f->perm[f->pj[k] - 1] < n) f->kept.push_back(k);
      }
      nkept = static_cast<long long>(f->kept.size());
      if (nkept > max_interaction) {
        return f->fail(BGRID_ERROR_CAPACITY_EXCEEDED,
                       format("%lld pairs exceed max_interaction = %d", nkept, max_interaction));
      }
      return {};
    });
    if (niac != nullptr && (st == BGRID_OK || st == BGRID_ERROR_CAPACITY_EXCEEDED)) {
      *niac = static_cast<int>(std::min<long long>(nkept, INT_MAX));
    }
    if (st != BGRID_OK) return st;
    const int m = n + nghost;
    std::fill(countiac, countiac + m, 0);
    for (std::size_t q = 0; q < f->kept.size(); ++q) {
      int k = f->kept[q];
      int a = f->perm[f->pi[k] - 1], b = f->perm[f->pj[k] - 1];
      pair_i[q] = a + 1;
      pair_j[q] = b + 1;
      ++countiac[a];
      ++countiac[b];
      w[q] = f->w[k];
      std::memcpy(&dwdx[q * dim], &f->dwdx[static_cast<std::size_t>(k) * dim],
                  sizeof(double) * dim);
    }
    return BGRID_OK;
  });
}

int bgrid_mpi_update_ghosts_double(bgrid_mpi_finder* finder, int ncomp, double* field) {
  return update_ghosts(finder, ncomp, field);
}

int bgrid_mpi_update_ghosts_int(bgrid_mpi_finder* finder, int ncomp, int* field) {
  return update_ghosts(finder, ncomp, field);
}

int bgrid_mpi_gather_double(bgrid_mpi_finder* finder, int n, const int* gid, int ncomp,
                            const double* field, double* out) {
  return gather(finder, n, gid, ncomp, field, out);
}

int bgrid_mpi_gather_int(bgrid_mpi_finder* finder, int n, const int* gid, int ncomp,
                         const int* field, int* out) {
  return gather(finder, n, gid, ncomp, field, out);
}

}  // extern "C"
