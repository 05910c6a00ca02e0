package io.github.stpiwc.fleet;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Properties;
import java.util.TreeMap;
import org.apache.flink.api.common.JobExecutionResult;
import org.apache.flink.runtime.testutils.MiniClusterResourceConfiguration;
import org.apache.flink.test.junit5.MiniClusterExtension;
import org.apache.kafka.clients.admin.Admin;
import org.apache.kafka.clients.admin.NewTopic;
import org.apache.kafka.clients.consumer.ConsumerConfig;
import org.apache.kafka.clients.consumer.ConsumerRecord;
import org.apache.kafka.clients.consumer.KafkaConsumer;
import org.apache.kafka.clients.producer.KafkaProducer;
import org.apache.kafka.clients.producer.ProducerConfig;
import org.apache.kafka.clients.producer.ProducerRecord;
import org.apache.kafka.common.serialization.StringDeserializer;
import org.apache.kafka.common.serialization.StringSerializer;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.RegisterExtension;
import org.junit.jupiter.api.io.TempDir;

/**
 * The fleet job between two topics of a real Kafka broker, started in this JVM from Kafka's own server
 * jars (KRaft, one combined broker and controller, on 127.0.0.1 only): fixes in from a topic of two
 * partitions keyed by vehicle, matches out through the transactional sink, read back committed only.
 * Run by {@code mvn -Pkafka test}.
 */
@Tag("kafka")
class FleetKafkaTest {

    @RegisterExtension
    static final MiniClusterExtension CLUSTER = new MiniClusterExtension(new MiniClusterResourceConfiguration.Builder()
            .setNumberTaskManagers(1).setNumberSlotsPerTaskManager(4).build());

    private static LoopbackKafka kafka;

    @TempDir
    static Path kafkaDir;

    @TempDir
    Path dir;

    @BeforeAll
    static void startKafka() throws Exception {
        kafka = new LoopbackKafka(kafkaDir);
    }

    @AfterAll
    static void stopKafka() {
        if (kafka != null) {
            kafka.close();
        }
    }

    @Test
    void fixesFromATopicGiveTheSingleProcessMatchesOnATopicExactlyOnce() throws Exception {
        String bootstrap = kafka.bootstrapServers();
        try (Admin admin = Admin.create(Map.of("bootstrap.servers", bootstrap))) {
            admin.createTopics(List.of(new NewTopic("fixes", 2, (short) 1), new NewTopic("matches", 2, (short) 1)))
                    .all().get();
        }
        List<String> lines = FleetRuns.fleetLines();
        Properties p = new Properties();
        p.put(ProducerConfig.BOOTSTRAP_SERVERS_CONFIG, bootstrap);
        p.put(ProducerConfig.KEY_SERIALIZER_CLASS_CONFIG, StringSerializer.class.getName());
        p.put(ProducerConfig.VALUE_SERIALIZER_CLASS_CONFIG, StringSerializer.class.getName());
        try (KafkaProducer<String, String> producer = new KafkaProducer<>(p)) {
            for (String l : lines) {
                producer.send(new ProducerRecord<>("fixes", l.substring(0, l.indexOf(',')), l));
            }
            producer.send(new ProducerRecord<>("fixes", "v0000", "v0000,not a time,41.7,12.6,1"));
            producer.flush();
        }

        FleetOptions o = FleetOptions.files(FleetRuns.MAP.toString(), "-", dir.resolve("out").toString(), 2).withCheckpointMs(200)
                .withKafka(bootstrap, "fixes", "matches", true);
        JobExecutionResult r = FleetRuns.run(o, s -> s, s -> { });
        assertEquals(1L, (Long) r.getAccumulatorResult(FleetJob.BAD_LINES), "the bad record is counted");

        Map<String, List<String>> got = new TreeMap<>();
        Properties c = new Properties();
        c.put(ConsumerConfig.BOOTSTRAP_SERVERS_CONFIG, bootstrap);
        c.put(ConsumerConfig.GROUP_ID_CONFIG, "test");
        c.put(ConsumerConfig.AUTO_OFFSET_RESET_CONFIG, "earliest");
        c.put(ConsumerConfig.ISOLATION_LEVEL_CONFIG, "read_committed");
        c.put(ConsumerConfig.KEY_DESERIALIZER_CLASS_CONFIG, StringDeserializer.class.getName());
        c.put(ConsumerConfig.VALUE_DESERIALIZER_CLASS_CONFIG, StringDeserializer.class.getName());
        int n = 0;
        try (KafkaConsumer<String, String> consumer = new KafkaConsumer<>(c)) {
            consumer.subscribe(List.of("matches"));
            long end = System.nanoTime() + Duration.ofSeconds(30).toNanos();
            int quiet = 0;
            while (System.nanoTime() < end && (n < lines.size() || quiet < 3)) {
                var records = consumer.poll(Duration.ofMillis(300));
                quiet = records.isEmpty() ? quiet + 1 : 0;
                for (ConsumerRecord<String, String> rec : records) {
                    n++;
                    assertTrue(rec.value().startsWith(rec.key() + ","), "keyed by vehicle: " + rec.key());
                    got.computeIfAbsent(rec.key(), k -> new ArrayList<>()).add(rec.value());
                }
            }
        }
        for (List<String> rows : got.values()) {
            rows.sort(Comparator.comparingInt(row -> Integer.parseInt(row.split(",", 3)[1])));
        }
        Map<String, List<String>> expected = FleetRuns.reference(lines, Files.createDirectories(dir.resolve("trips")));
        assertEquals(expected, got);
        assertEquals(lines.size(), n, "one committed match per fix, none twice");
    }
}
