package io.github.stpiwc.fleet;

import io.github.stpiwc.matching.MatcherState;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import org.apache.flink.api.common.typeutils.SimpleTypeSerializerSnapshot;
import org.apache.flink.api.common.typeutils.TypeSerializerSnapshot;
import org.apache.flink.api.common.typeutils.base.TypeSerializerSingleton;
import org.apache.flink.core.memory.DataInputView;
import org.apache.flink.core.memory.DataOutputView;

/**
 * Flink's serializer of a matcher's online state: the value's own Java serialization, length first.
 * A state is immutable, so copying returns it; the heap state backend keeps it as an object and
 * serializes it only when a checkpoint is taken.
 */
public final class MatcherStateSerializer extends TypeSerializerSingleton<MatcherState> {

    private static final long serialVersionUID = 1L;
    public static final MatcherStateSerializer INSTANCE = new MatcherStateSerializer();

    @Override
    public boolean isImmutableType() {
        return true;
    }

    @Override
    public MatcherState createInstance() {
        return null;
    }

    @Override
    public MatcherState copy(MatcherState from) {
        return from;
    }

    @Override
    public MatcherState copy(MatcherState from, MatcherState reuse) {
        return from;
    }

    @Override
    public int getLength() {
        return -1;
    }

    @Override
    public void serialize(MatcherState record, DataOutputView target) throws IOException {
        byte[] b = bytes(record);
        target.writeInt(b.length);
        target.write(b);
    }

    @Override
    public MatcherState deserialize(DataInputView source) throws IOException {
        byte[] b = new byte[source.readInt()];
        source.readFully(b);
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(b))) {
            return (MatcherState) in.readObject();
        } catch (ClassNotFoundException e) {
            throw new IOException("matcher state of an unknown class: " + e.getMessage(), e);
        }
    }

    @Override
    public MatcherState deserialize(MatcherState reuse, DataInputView source) throws IOException {
        return deserialize(source);
    }

    @Override
    public void copy(DataInputView source, DataOutputView target) throws IOException {
        int n = source.readInt();
        target.writeInt(n);
        target.write(source, n);
    }

    /** The state's Java serialization: what a checkpoint holds of one vehicle's matcher. */
    public static byte[] bytes(MatcherState state) throws IOException {
        ByteArrayOutputStream b = new ByteArrayOutputStream(256);
        try (ObjectOutputStream out = new ObjectOutputStream(b)) {
            out.writeObject(state);
        }
        return b.toByteArray();
    }

    @Override
    public TypeSerializerSnapshot<MatcherState> snapshotConfiguration() {
        return new Snapshot();
    }

    /** The serializer's snapshot: it has no configuration. */
    public static final class Snapshot extends SimpleTypeSerializerSnapshot<MatcherState> {
        public Snapshot() {
            super(() -> INSTANCE);
        }
    }
}
