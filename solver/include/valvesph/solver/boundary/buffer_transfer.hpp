// Particles moving between the fluid and the buffer zones at the end of a step (Tafuni et al.
// 2018, Sec. 2), the same rules whichever way the flow goes through an opening: fluid entering
// a zone becomes a buffer particle; a buffer particle crossing the interface into the lumen
// becomes fluid where no fluid particle is within kHandOverGap spacings (else it waits, and is
// dropped one spacing past the interface); a buffer particle crossing the opening plane (or the
// off-plane cap the zone reaches, Opening::beyond) is deleted; a column of the zone with room
// at its outer end while its particles move into the lumen gets a new particle there
// (buffer_columns.hpp).
#pragma once
#include <vector>

#include "valvesph/solver/boundary/buffer_columns.hpp"
#include "valvesph/solver/boundary/opening.hpp"
#include "valvesph/solver/system.hpp"

namespace vsph::solver::boundary {

/// Room a buffer particle needs to become fluid: no fluid particle nearer, in spacings.
inline constexpr double kHandOverGap = 0.5;

/// Mass moved per opening (kg) and particle counts, accumulated over calls. `dropped`: buffer
/// particles that found no room in the lumen one spacing past the interface, deleted there.
struct TransferTally {
  double to_fluid = 0, to_buffer = 0, created = 0, deleted = 0, dropped = 0;
  long n_to_fluid = 0, n_to_buffer = 0, n_created = 0, n_deleted = 0, n_dropped = 0;
};

/// Applies the moves for every opening (each with its buffer body set; columns[o] its zone's
/// columns) and re-sorts nothing: new particles are appended and deleted ones marked
/// (body_index -1), so the caller sorts. A particle jittering about an interface only changes
/// body (creation depends on the room at the outer end, not on crossings), so no hysteresis.
void transfer_particles(System& s, const std::vector<Opening>& openings,
                        const std::vector<ZoneColumns>& columns, int fluid_body,
                        std::vector<TransferTally>& tally);

/// The "flags" bit a buffer body's particles carry (kFlagInletBuffer / kFlagOutletBuffer by
/// the body's name, 0 for another body).
int32_t buffer_flag(const System& s, int body);

}  // namespace vsph::solver::boundary
