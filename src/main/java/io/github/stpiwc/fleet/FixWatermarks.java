package io.github.stpiwc.fleet;

import org.apache.flink.api.common.eventtime.Watermark;
import org.apache.flink.api.common.eventtime.WatermarkGenerator;
import org.apache.flink.api.common.eventtime.WatermarkOutput;

/**
 * The bounded out-of-orderness watermark, moved on by every fix (not by a wall-clock period): the
 * event time up to which no fix may come any more is the latest fix's time less the bound. Whether a
 * fix is late then depends on the order of the input alone, not on how fast it was read.
 */
final class FixWatermarks implements WatermarkGenerator<FixInput> {

    private final long boundMs;
    private long emitted = Long.MIN_VALUE;

    FixWatermarks(long boundMs) {
        this.boundMs = boundMs;
    }

    @Override
    public void onEvent(FixInput input, long timestampMs, WatermarkOutput out) {
        if (input.isFix()) {
            long w = timestampMs - boundMs - 1;
            if (w > emitted) {
                emitted = w;
                out.emitWatermark(new Watermark(w));
            }
        }
    }

    @Override
    public void onPeriodicEmit(WatermarkOutput out) {
        // moved on by the fixes alone
    }
}
