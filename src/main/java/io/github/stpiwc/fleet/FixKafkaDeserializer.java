package io.github.stpiwc.fleet;

import java.nio.charset.StandardCharsets;
import org.apache.flink.api.common.typeinfo.TypeInformation;
import org.apache.flink.connector.kafka.source.reader.deserializer.KafkaRecordDeserializationSchema;
import org.apache.flink.util.Collector;
import org.apache.kafka.clients.consumer.ConsumerRecord;

/** A Kafka record's value as one fix line; a bad one named by topic, partition and offset. */
final class FixKafkaDeserializer implements KafkaRecordDeserializationSchema<FixInput> {

    private static final long serialVersionUID = 1L;

    @Override
    public void deserialize(ConsumerRecord<byte[], byte[]> record, Collector<FixInput> out) {
        String text = record.value() == null ? "" : new String(record.value(), StandardCharsets.UTF_8);
        if (!FixCsv.isHeaderOrBlank(text)) {
            out.collect(FixCsv.parse(text, record.topic() + "-" + record.partition(), record.offset(),
                    System.currentTimeMillis()));
        }
    }

    @Override
    public TypeInformation<FixInput> getProducedType() {
        return TypeInformation.of(FixInput.class);
    }
}
