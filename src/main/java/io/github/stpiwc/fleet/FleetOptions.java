package io.github.stpiwc.fleet;

import io.github.stpiwc.api.MatchOptions;
import io.github.stpiwc.matching.Strategy;
import io.github.stpiwc.osm.LoadOptions;
import io.github.stpiwc.osm.RoadProfile;
import java.io.Serializable;

/**
 * How the fleet job runs: where fixes come from and matches go, and the matching and streaming
 * parameters. Exactly one input (a fixes file, or a Kafka topic); at least one output.
 *
 * @param osm             the map, a path every task manager can read (OSM XML, plain or gzip, or OSM PBF)
 * @param profile         the roads kept
 * @param budgets         the limits on reading the map (PBF: bytes, elements, inflation), as {@code match} takes them
 * @param strategy        the strategy of every vehicle
 * @param matching        the parameters of the matcher (STP, IWC, TP), as {@code match} takes them
 * @param fixes           the fixes file (or folder); {@code null} with Kafka input
 * @param kafkaBootstrap  Kafka's bootstrap servers; {@code null} without Kafka
 * @param inTopic         the topic fixes come from; {@code null} with file input
 * @param kafkaBounded    whether the Kafka source stops at the offsets it found at start (a replay)
 * @param out             folder of the matches, late fixes and bad lines; {@code null} for Kafka only
 * @param outTopic        the topic matches go to (transactional); {@code null} for files only
 * @param parallelism     parallel matching tasks
 * @param maxOutOfOrderMs how late a fix may arrive behind the latest of the stream [ms]
 * @param idleMs          event time after a vehicle's last fix at which its trip is finished [ms]
 * @param checkpointMs    checkpoint interval [ms]: matches are committed at each checkpoint
 * @param reading         how the lines are read: columns, units, zone (as {@code match}), a topic's columns
 * @param follow          whether {@code fixes} is a folder watched for new files until the job is stopped
 */
public record FleetOptions(String osm, RoadProfile profile, LoadOptions budgets, Strategy strategy, MatchOptions matching,
                           String fixes,
                           String kafkaBootstrap, String inTopic, boolean kafkaBounded, String out, String outTopic,
                           int parallelism, long maxOutOfOrderMs, long idleMs, long checkpointMs,
                           FixReading reading, boolean follow)
        implements Serializable {

    public FleetOptions {
        if (osm == null) {
            throw new IllegalArgumentException("--osm is required");
        }
        if (budgets == null || matching == null || reading == null) {
            throw new IllegalArgumentException("the map budgets, matching and reading options must be given");
        }
        if (follow && fixes == null) {
            throw new IllegalArgumentException("--follow watches a folder of fixes files");
        }
        if ((fixes == null) == (inTopic == null)) {
            throw new IllegalArgumentException("give one input: --fixes FILE, or --kafka-bootstrap and --in-topic");
        }
        if ((inTopic != null || outTopic != null) && kafkaBootstrap == null) {
            throw new IllegalArgumentException("--in-topic and --out-topic need --kafka-bootstrap");
        }
        if (out == null && outTopic == null) {
            throw new IllegalArgumentException("give an output: --out DIR and/or --out-topic");
        }
        if (parallelism < 1) {
            throw new IllegalArgumentException("--parallelism must be >= 1: " + parallelism);
        }
        if (maxOutOfOrderMs < 0) {
            throw new IllegalArgumentException("--max-out-of-order must be >= 0 s");
        }
        if (idleMs <= 0) {
            throw new IllegalArgumentException("--idle-timeout must be > 0 s");
        }
        if (checkpointMs < 10) {
            throw new IllegalArgumentException("--checkpoint-interval must be >= 0.01 s");
        }
    }

    /** File input and output, TP with the default options (online, lag 2), 5 s out of order, 120 s idle, checkpoints every second. */
    public static FleetOptions files(String osm, String fixes, String out, int parallelism) {
        return new FleetOptions(osm, RoadProfile.CAR, LoadOptions.defaults(), Strategy.TP, MatchOptions.defaults(),
                fixes, null, null, false, out, null, parallelism, 5_000, 120_000, 1_000,
                FixReading.defaults(), false);
    }

    /** The same with other matching options. */
    public FleetOptions withMatching(MatchOptions other) {
        return new FleetOptions(osm, profile, budgets, strategy, other, fixes, kafkaBootstrap, inTopic, kafkaBounded, out,
                outTopic, parallelism, maxOutOfOrderMs, idleMs, checkpointMs, reading, follow);
    }

    public FleetOptions withOrder(long maxOutOfOrder, long idle) {
        return new FleetOptions(osm, profile, budgets, strategy, matching, fixes, kafkaBootstrap, inTopic, kafkaBounded, out,
                outTopic, parallelism, maxOutOfOrder, idle, checkpointMs, reading, follow);
    }

    public FleetOptions withCheckpointMs(long ms) {
        return new FleetOptions(osm, profile, budgets, strategy, matching, fixes, kafkaBootstrap, inTopic, kafkaBounded, out,
                outTopic, parallelism, maxOutOfOrderMs, idleMs, ms, reading, follow);
    }

    /** The same job reading from and writing to Kafka topics (bounded: stops at the offsets found at start). */
    public FleetOptions withKafka(String bootstrap, String in, String outTo, boolean bounded) {
        return new FleetOptions(osm, profile, budgets, strategy, matching, in == null ? fixes : null, bootstrap, in, bounded, out,
                outTo, parallelism, maxOutOfOrderMs, idleMs, checkpointMs, reading, follow);
    }

    public FleetOptions withFixes(String file) {
        return new FleetOptions(osm, profile, budgets, strategy, matching, file, kafkaBootstrap, null, kafkaBounded, out,
                outTopic, parallelism, maxOutOfOrderMs, idleMs, checkpointMs, reading, follow);
    }

    /** The same with other reading options. */
    public FleetOptions withReading(FixReading other) {
        return new FleetOptions(osm, profile, budgets, strategy, matching, fixes, kafkaBootstrap, inTopic, kafkaBounded, out,
                outTopic, parallelism, maxOutOfOrderMs, idleMs, checkpointMs, other, follow);
    }

    /** The same watching a folder for new files until stopped. */
    public FleetOptions following(String folder) {
        return new FleetOptions(osm, profile, budgets, strategy, matching, folder, kafkaBootstrap, null, kafkaBounded, out,
                outTopic, parallelism, maxOutOfOrderMs, idleMs, checkpointMs, reading, true);
    }
}
