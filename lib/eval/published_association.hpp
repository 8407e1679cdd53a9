// The association a running radregd published, scored against the truth: every published state
// says whether its track is associated and with which ADS-B flight (FilteredTrack::associated,
// icao24); its attribution (ScoredState::truth) says which aircraft it really is. Unlike
// association_score.hpp (the Associator's decisions on the radar's own track numbers), this
// scores what leaves radreg, whatever made the track: radar numbers, renumberings or radreg's
// own tracking.
//
// A state's association is correct when the flight is its truth's own ADS-B flight (the
// aircraft's address; a non-cooperative aircraft, a false plot or a ghost have none, so any
// association of theirs is wrong).
//   per state: precision = correct / associated; recall = correct / states of cooperative truths
//              (after the settle time of their track: the association needs min_votes plots);
//   per track: the (output track, flight) pairs ever published; precision = pairs whose flight
//              is the own flight of the majority truth of the states published with that pair
//              / all pairs (a track that really changed aircraft — a tracker swap at a crossing
//              — and was then associated anew with the second one is right twice; carrying the
//              first association over the swap is wrong once); recall = eligible truths (real,
//              cooperative, with >= min_states scored states) associated with their own flight
//              by at least one state / eligible truths.
#pragma once

#include <vector>

#include "eval/score.hpp"

namespace radreg {

/// A published (track, flight) pair whose states were mostly another aircraft (diagnostics).
struct WrongPair {
  TrackNumber track = 0;
  Icao24 flight = 0;          ///< the flight published
  std::size_t truth = 0;      ///< the majority truth of its states (kNoTruth: false plots)
  std::size_t states = 0;     ///< states published with the pair
  Time first = 0.0, last = 0.0;
};

struct PublishedAssociationScore {
  std::size_t states = 0, associated = 0, correct = 0, cooperative_states = 0, correct_cooperative = 0;
  double state_precision = 1.0, state_recall = 0.0;
  std::size_t pairs = 0, correct_pairs = 0;
  double track_precision = 1.0;
  std::size_t eligible_truths = 0, recalled_truths = 0;
  double track_recall = 0.0;
  std::size_t non_cooperative_associated = 0;  ///< tracks of non-cooperative aircraft ever associated
  std::size_t false_associated = 0;            ///< tracks of false plots ever associated
  std::vector<WrongPair> wrong_pairs;
};

PublishedAssociationScore score_published_association(const SimOutput& sim, const std::vector<ScoredState>& states,
                                                      double settle_s, std::size_t min_states = 10);

}  // namespace radreg
