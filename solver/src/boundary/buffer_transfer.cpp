#include "valvesph/solver/boundary/buffer_transfer.hpp"

#include <algorithm>
#include <utility>

#include "valvesph/core/check.hpp"

namespace vsph::solver::boundary {

int32_t buffer_flag(const System& s, int body) {
  const std::string& n = s.store.body(body).name;
  return n == "inlet_buffer" ? kFlagInletBuffer : n == "outlet_buffer" ? kFlagOutletBuffer : 0;
}

namespace {

constexpr int32_t kBufferBits = kFlagInletBuffer | kFlagOutletBuffer;

// Copies every field of particle `from` to `to` except the id and the body index.
void copy_particle(ParticleStore& st, size_t from, size_t to) {
  for (const FieldInfo& f : st.fields()) {
    if (f.name == "id" || f.name == ParticleStore::kBodyField) continue;
    const size_t c = static_cast<size_t>(f.components);
    if (f.integer) {
      int32_t* p = st.ints(f.name);
      std::copy_n(p + c * from, c, p + c * to);
    } else {
      double* p = st.real(f.name);
      std::copy_n(p + c * from, c, p + c * to);
    }
  }
}

}  // namespace

void transfer_particles(System& s, const std::vector<Opening>& openings,
                        const std::vector<ZoneColumns>& columns, int fluid_body,
                        std::vector<TransferTally>& tally) {
  ParticleStore& st = s.store;
  tally.resize(openings.size());
  VSPH_CHECK(columns.size() == openings.size(),
             "open boundaries: " << columns.size() << " column sets for " << openings.size()
                                 << " openings");
  VSPH_CHECK(st.has("opening_id"), "open boundaries: the particles have no opening_id field");
  const double* x = st.real("position");
  const double* v = st.real("velocity");
  const int32_t* oid = st.ints("opening_id");
  const int nb = static_cast<int>(st.bodies().size());

  // Decide first, without touching the store: appending needs it still grouped by body.
  struct Move {
    size_t i, o;
  };
  std::vector<Move> to_buffer, to_fluid, gone, dropped;
  std::vector<std::vector<size_t>> zone(openings.size());  // each zone's particles after the moves
  const BodyRange& fr = st.body(fluid_body);
  std::vector<uint8_t> leaving(st.size(), 0);  // fluid particles becoming buffer
  for (size_t i = fr.begin; i < fr.end; ++i)
    for (size_t o = 0; o < openings.size(); ++o) {
      const Opening& op = openings[o];
      const double d = op.depth_of(x + 3 * i);
      if (d >= op.depth || d < -op.depth || op.lateral(x + 3 * i) >= op.reach) continue;
      to_buffer.push_back({i, o});
      zone[o].push_back(i);
      leaving[i] = 1;
      break;
    }
  // A buffer particle crossing into the lumen becomes fluid only with room: none of the fluid
  // within kHandOverGap. Under outlet backflow the columns' lattice meets fluid anywhere, and a
  // particle handed over onto another stayed a coincident pair (the Wendland gradient vanishes
  // at r = 0: no pressure force parts them) until its density ran out of the band (2 mm arch,
  // 0.45 s). Held one spacing past the interface, it is dropped (counted apart).
  const double gap = kHandOverGap * s.spacing, gap2 = gap * gap;
  const Domain& dom = s.grid.domain();
  std::vector<size_t> handed;  // handed over this step: fluid for the room test too
  auto crowded = [&](const double* xi) {
    bool near = false;
    s.grid.for_each_neighbour(xi, x, body_bit(fluid_body), CellGrid::npos,
                              [&](size_t j, double, double, double, double r2) {
                                if (r2 < gap2 && !leaving[j]) near = true;
                              });
    for (size_t j : handed) {
      double r2 = 0.0;
      for (int a = 0; a < 3; ++a) {
        const double dx = dom.separation(xi[a], x[3 * j + a], a);
        r2 += dx * dx;
      }
      if (r2 < gap2) near = true;
    }
    return near;
  };
  for (int b = 0; b < nb; ++b) {
    bool is_buffer = false;
    for (const Opening& op : openings) is_buffer = is_buffer || op.body == b;
    if (!is_buffer) continue;
    const BodyRange& br = st.body(b);
    for (size_t i = br.begin; i < br.end; ++i) {
      const int32_t o = oid[i];
      VSPH_CHECK(o >= 0 && static_cast<size_t>(o) < openings.size() &&
                     openings[static_cast<size_t>(o)].body == b,
                 "open boundaries: particle " << st.ints("id")[i] << " of body " << br.name
                                              << " has opening_id " << o
                                              << ", not an opening of that body");
      const size_t k = static_cast<size_t>(o);
      const Opening& op = openings[k];
      const double d = op.depth_of(x + 3 * i);
      if (d >= op.depth && !crowded(x + 3 * i)) {
        to_fluid.push_back({i, k});
        handed.push_back(i);
      } else if (d >= op.depth + s.spacing)
        dropped.push_back({i, k});
      else if (d >= op.depth)
        zone[k].push_back(i);  // waits for room
      else if (d < -op.beyond)
        gone.push_back({i, k});
      else
        zone[k].push_back(i);
    }
  }

  // New particles at the columns' outer ends, with the state of the particle they copy.
  std::vector<std::vector<Refill>> refill(openings.size());
  std::vector<size_t> per_body(static_cast<size_t>(nb), 0);
  for (size_t o = 0; o < openings.size(); ++o) {
    refill[o] = columns[o].refills(openings[o], x, v, zone[o]);
    per_body[static_cast<size_t>(openings[o].body)] += refill[o].size();
  }
  // Highest body first: appending to a body below the last particle's leaves the ranges stale
  // (the caller sorts) instead of re-reading them from a store no longer grouped.
  for (int b = nb - 1; b >= 0; --b) {
    if (per_body[static_cast<size_t>(b)] == 0) continue;
    size_t k = s.create_particles(b, per_body[static_cast<size_t>(b)]);
    double* xp = st.real("position");
    int32_t* op_id = st.ints("opening_id");
    int32_t* fl = st.has("flags") ? st.ints("flags") : nullptr;
    const double* mass = st.real("mass");
    for (size_t o = 0; o < openings.size(); ++o) {
      if (openings[o].body != b) continue;
      for (const Refill& r : refill[o]) {
        copy_particle(st, r.from, k);
        std::copy(r.x.begin(), r.x.end(), xp + 3 * k);
        op_id[k] = static_cast<int32_t>(o);
        if (fl) fl[k] = (fl[k] & ~kBufferBits) | buffer_flag(s, b);
        tally[o].created += mass[k];
        ++tally[o].n_created;
        ++k;
      }
    }
  }

  // Relabel (the store is re-grouped by the caller's sort).
  const double* m = st.real("mass");
  int32_t* body = st.ints(ParticleStore::kBodyField);
  int32_t* oid_w = st.ints("opening_id");
  int32_t* flags = st.has("flags") ? st.ints("flags") : nullptr;
  for (const Move& mv : to_buffer) {
    body[mv.i] = openings[mv.o].body;
    oid_w[mv.i] = static_cast<int32_t>(mv.o);
    if (flags) flags[mv.i] = (flags[mv.i] & ~kBufferBits) | buffer_flag(s, openings[mv.o].body);
    tally[mv.o].to_buffer += m[mv.i];
    ++tally[mv.o].n_to_buffer;
  }
  for (const Move& mv : to_fluid) {
    body[mv.i] = fluid_body;
    oid_w[mv.i] = -1;
    if (flags) flags[mv.i] &= ~kBufferBits;
    tally[mv.o].to_fluid += m[mv.i];
    ++tally[mv.o].n_to_fluid;
  }
  for (const Move& mv : gone) {
    body[mv.i] = -1;
    tally[mv.o].deleted += m[mv.i];
    ++tally[mv.o].n_deleted;
  }
  for (const Move& mv : dropped) {
    body[mv.i] = -1;
    tally[mv.o].dropped += m[mv.i];
    ++tally[mv.o].n_dropped;
  }
}

}  // namespace vsph::solver::boundary
