# One candidate mechanism of a mismatch analysis (discrepancy::CandidateOutcome), in rank order.
string name                       # library name, e.g. rolling_resistance
string status                     # winner | fitted | screened | unavailable
string why                        # why it is not the winner (or why it is unavailable); "" for the winner
string parameter                  # what its strength is, with its unit, e.g. "rolling_friction (-)"
float64 off_value                 # strength that leaves the baseline unchanged
float64 screening_value           # strength of its screening runs
float64 screening_gain            # chi-square a best amplitude would remove (linear estimate)
float64 screening_cosine          # of its signature and the residual, baseline directions removed
float64 screening_amplitude       # best amplitude (1 = the screening value)
bool fitted                       # the fields below are set
float64 strength                  # fitted strength (a pair "a+b": a's)
float64[] strengths               # a pair: both members' fitted strengths (empty for one candidate)
float64 strength_lower            # its uncertainty interval
float64 strength_upper
float64[] free_values             # the baseline's free parameters refitted with it
float64 chi2
float64 aic                       # chi2 + 2 (k + 1)
float64 heldout_chi2              # leave-one-condition-out
float64 heldout_rms               # rms held-out z (noise units)
uint32 runs                       # simulations its fit took
