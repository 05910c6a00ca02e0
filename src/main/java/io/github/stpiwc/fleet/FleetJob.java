package io.github.stpiwc.fleet;

import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.time.Instant;
import java.util.Locale;
import java.util.function.UnaryOperator;
import org.apache.flink.api.common.eventtime.WatermarkStrategy;
import org.apache.flink.api.common.serialization.SerializationSchema;
import org.apache.flink.api.common.serialization.SimpleStringEncoder;
import org.apache.flink.api.common.typeinfo.Types;
import org.apache.flink.api.connector.source.Source;
import org.apache.flink.connector.base.DeliveryGuarantee;
import org.apache.flink.connector.file.sink.FileSink;
import org.apache.flink.connector.file.src.FileSource;
import org.apache.flink.connector.kafka.sink.KafkaRecordSerializationSchema;
import org.apache.flink.connector.kafka.sink.KafkaSink;
import org.apache.flink.connector.kafka.source.KafkaSource;
import org.apache.flink.connector.kafka.source.enumerator.initializer.OffsetsInitializer;
import org.apache.flink.core.execution.CheckpointingMode;
import org.apache.flink.core.fs.Path;
import org.apache.flink.streaming.api.datastream.DataStream;
import org.apache.flink.streaming.api.datastream.SingleOutputStreamOperator;
import org.apache.flink.streaming.api.environment.StreamExecutionEnvironment;
import org.apache.flink.streaming.api.functions.sink.filesystem.OutputFileConfig;
import org.apache.flink.streaming.api.functions.sink.filesystem.bucketassigners.BasePathBucketAssigner;
import org.apache.flink.streaming.api.functions.sink.filesystem.rollingpolicies.OnCheckpointRollingPolicy;

/**
 * The fleet job: fixes of many vehicles in (a file or a Kafka topic), event time with a bounded
 * out-of-orderness watermark, keyed by vehicle, each vehicle matched online by {@link VehicleMatcher},
 * matched rows out exactly once (a file sink committed on checkpoints, or a transactional Kafka sink).
 * Late fixes and bad lines are side outputs, counted and written to {@code OUT/late/} and {@code OUT/bad/}.
 */
public final class FleetJob {

    /** Accumulators of the job's result. */
    static final String FIXES = "fixes";
    static final String BAD_LINES = "badLines";
    static final String LATE_FIXES = "lateFixes";
    static final String ROWS = "rows";
    static final String MATCHED = "matched";
    static final String CHANGED_FILES = "changedFiles";

    private FleetJob() {
    }

    /** The streams of a built job, for a caller that adds its own sinks (tests, the benchmark). */
    public record Streams(DataStream<MatchRow> matches, DataStream<FleetFix> late, DataStream<String> bad,
                          DataStream<VehicleFinished> finished) {
    }

    /**
     * Adds the job to an environment: checkpointing, source, matching and sinks.
     *
     * @param tap applied to the matched rows before the sinks (identity for the job as it is)
     */
    public static Streams build(StreamExecutionEnvironment env, FleetOptions o, UnaryOperator<DataStream<MatchRow>> tap) {
        return build(env, o, in -> in, tap);
    }

    /**
     * Adds the job to an environment, with a step between the source and the parsing of its lines
     * (tests slow the input down with it, so that checkpoints complete mid-stream).
     */
    static Streams build(StreamExecutionEnvironment env, FleetOptions o, UnaryOperator<DataStream<FixInput>> inputTap,
                         UnaryOperator<DataStream<MatchRow>> tap) {
        env.enableCheckpointing(o.checkpointMs(), CheckpointingMode.EXACTLY_ONCE);
        env.setParallelism(o.parallelism());
        WatermarkStrategy<FixInput> watermarks = WatermarkStrategy
                .<FixInput>forGenerator(c -> new FixWatermarks(o.maxOutOfOrderMs()))
                .withTimestampAssigner((in, ts) -> in.isFix() ? in.fix().timeMs() : Long.MIN_VALUE);
        DataStream<FixInput> inputs;
        if (o.fixes() != null) {
            // one reader: the file is read in its order, the watermark follows it
            inputs = env.fromSource(fileSource(o), watermarks, "fixes").uid("fixes").setParallelism(1);
        } else {
            inputs = env.fromSource(kafkaSource(o), watermarks.withIdleness(Duration.ofSeconds(10)), "fixes")
                    .uid("fixes");
        }
        return build(inputTap.apply(inputs), o, tap);
    }

    /** The job from a stream of read lines on (the benchmark brings its own source). */
    static Streams build(DataStream<FixInput> inputs, FleetOptions o, UnaryOperator<DataStream<MatchRow>> tap) {
        SingleOutputStreamOperator<FleetFix> fixes = inputs.process(new SplitBadLines()).name("parse").uid("parse")
                .setParallelism(inputs.getParallelism());
        SingleOutputStreamOperator<MatchRow> matched = fixes
                .keyBy(FleetFix::vehicleId, Types.STRING)
                .process(new VehicleMatcher(o.osm(), o.profile(), o.budgets(), o.strategy(), o.matching(), o.idleMs()))
                .name("match " + o.strategy().code()).uid("match");
        DataStream<MatchRow> rows = tap.apply(matched);
        DataStream<FleetFix> late = matched.getSideOutput(VehicleMatcher.LATE);
        DataStream<String> bad = fixes.getSideOutput(SplitBadLines.BAD);
        if (o.out() != null) {
            String out = o.out();
            rows.sinkTo(FileSink.forBulkFormat(new Path(out, "matches"), MatchRowsWriter.factory())
                    .withBucketAssigner(new BasePathBucketAssigner<>())
                    .withOutputFileConfig(OutputFileConfig.builder().withPartPrefix("matches").withPartSuffix(".csv")
                            .build())
                    .build()).name("matches to files").uid("matches-files");
            late.map(FleetJob::line).name("late fix as text").uid("late-text")
                    .sinkTo(lines(out, "late")).name("late fixes to files").uid("late-files");
            bad.sinkTo(lines(out, "bad")).name("bad lines to files").uid("bad-files").setParallelism(1);
        }
        if (o.outTopic() != null) {
            rows.sinkTo(kafkaSink(o)).name("matches to Kafka").uid("matches-kafka");
        }
        return new Streams(rows, late, bad, matched.getSideOutput(VehicleMatcher.FINISHED));
    }

    /** A late fix as a line of the fleet's input. */
    static String line(FleetFix f) {
        return f.vehicleId() + "," + Instant.ofEpochMilli(f.timeMs()) + ","
                + String.format(Locale.ROOT, "%.7f,%.7f,%s", f.latDeg(), f.lonDeg(),
                Double.isNaN(f.speedMps()) ? "" : String.format(Locale.ROOT, "%.2f", f.speedMps()));
    }

    private static FileSink<String> lines(String out, String folder) {
        return FileSink.forRowFormat(new Path(out, folder), new SimpleStringEncoder<String>("UTF-8"))
                .withBucketAssigner(new BasePathBucketAssigner<>())
                .withRollingPolicy(OnCheckpointRollingPolicy.build())
                .withOutputFileConfig(OutputFileConfig.builder().withPartPrefix(folder).withPartSuffix(".txt").build())
                .build();
    }

    /** The fixes file, or every file of a folder (each by its own header); with --follow, new files as they come. */
    private static Source<FixInput, ?, ?> fileSource(FleetOptions o) {
        Path p = new Path(java.nio.file.Path.of(o.fixes()).toAbsolutePath().toUri());
        FileSource.FileSourceBuilder<FixInput> b = FileSource.forBulkFileFormat(new FixFiles(o.reading().trip()), p);
        if (o.follow()) {
            b.monitorContinuously(FOLLOW_POLL);
        }
        return b.build();
    }

    /** How often a followed folder is listed for new files. */
    static final Duration FOLLOW_POLL = Duration.ofSeconds(1);

    private static KafkaSource<FixInput> kafkaSource(FleetOptions o) {
        var b = KafkaSource.<FixInput>builder()
                .setBootstrapServers(o.kafkaBootstrap())
                .setTopics(o.inTopic())
                .setGroupId("stp-iwc-fleet")
                .setStartingOffsets(OffsetsInitializer.earliest())
                .setDeserializer(new FixKafkaDeserializer(o.reading()));
        if (o.kafkaBounded()) {
            b.setBounded(OffsetsInitializer.latest());
        }
        return b.build();
    }

    /** A matched row's Kafka key: its vehicle, so that a vehicle's rows stay in one partition, in order. */
    static final class VehicleKey implements SerializationSchema<MatchRow> {
        private static final long serialVersionUID = 1L;

        @Override
        public byte[] serialize(MatchRow row) {
            return row.vehicleId().getBytes(StandardCharsets.UTF_8);
        }
    }

    /** A matched row's Kafka value: its output line. */
    static final class RowLine implements SerializationSchema<MatchRow> {
        private static final long serialVersionUID = 1L;

        @Override
        public byte[] serialize(MatchRow row) {
            return row.line().getBytes(StandardCharsets.UTF_8);
        }
    }

    private static KafkaSink<MatchRow> kafkaSink(FleetOptions o) {
        return KafkaSink.<MatchRow>builder()
                .setBootstrapServers(o.kafkaBootstrap())
                .setRecordSerializer(KafkaRecordSerializationSchema.<MatchRow>builder()
                        .setTopic(o.outTopic())
                        .setKeySerializationSchema(new VehicleKey())
                        .setValueSerializationSchema(new RowLine())
                        .build())
                .setDeliveryGuarantee(DeliveryGuarantee.EXACTLY_ONCE)
                .setTransactionalIdPrefix("stp-iwc-fleet-" + o.outTopic())
                // within the broker's default transaction.max.timeout.ms (15 min)
                .setProperty("transaction.timeout.ms", "600000")
                .build();
    }
}
