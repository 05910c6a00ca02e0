package io.github.stpiwc.iwc;

/**
 * An IWC variant: picks the best of several candidate roads of one step from the parameters
 * d, a and b (thesis section 2.3). Implementations are stateless and thread-safe.
 */
public interface CandidateScorer {

    /** The variant this scorer implements. */
    Variant variant();

    /**
     * The best candidate of a step with at least two candidates; ties go to the lower (way id,
     * segment index) (spec section 8).
     */
    Choice choose(StepGeometry step);

    /** The scorer of a variant. */
    static CandidateScorer of(Variant variant, IwcParameters parameters) {
        return switch (variant) {
            case S0 -> new ConstantWeightScorer(parameters.constantWd());
            case GV -> new GeneralizedScorer();
            case AV -> new AdvancedScorer(parameters.epsDistanceM(), parameters.epsAngleRad());
            case IWC -> new ClassicIwcScorer(parameters.epsDistanceM(), parameters.epsAngleRad());
        };
    }
}
