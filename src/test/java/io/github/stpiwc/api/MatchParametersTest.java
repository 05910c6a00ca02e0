package io.github.stpiwc.api;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import io.github.stpiwc.iwc.IwcParameters;
import io.github.stpiwc.network.SegmentIndex;
import io.github.stpiwc.stp.StpParameters;
import io.github.stpiwc.tp.TpParameters;
import io.github.stpiwc.trajectory.EpochUnit;
import io.github.stpiwc.trajectory.TripOptions;
import java.lang.reflect.RecordComponent;
import java.util.HashMap;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** The one table of matching parameters: every record component offered, defaults and values through the records. */
class MatchParametersTest {

    private static MatchParameter named(String name) {
        return MatchParameters.ALL.stream().filter(p -> p.name().equals(name)).findFirst().orElseThrow();
    }

    @Test
    void everyComponentOfTheMatchingRecordsIsOfferedOnce() {
        Set<String> paths = new HashSet<>();
        for (MatchParameter p : MatchParameters.ALL) {
            assertTrue(paths.add(p.group() + ":" + p.path()), "offered twice: " + p.path());
        }
        for (var record : List.of(Map.entry("stp.", StpParameters.class), Map.entry("iwc.", IwcParameters.class),
                Map.entry("tp.", TpParameters.class))) {
            for (RecordComponent c : record.getValue().getRecordComponents()) {
                String group = record.getKey().substring(0, record.getKey().length() - 1).toUpperCase();
                assertTrue(paths.contains(group + ":" + record.getKey() + c.getName()),
                        "no parameter sets " + record.getValue().getSimpleName() + "." + c.getName());
            }
        }
    }

    @Test
    void everyNumberHasARangeThatHoldsItsDefaultAndRefusesWhatLiesPastItsMost() {
        for (MatchParameter p : MatchParameters.ALL) {
            Class<?> t = MatchParameters.type(p);
            boolean number = t == int.class || t == long.class || t == double.class;
            if (!number || p.codec() != null) {
                continue;
            }
            assertTrue(p.range() != null, p.flag() + " has no range");
            assertTrue(p.range().contains((Number) MatchParameters.defaultValue(p)), p.flag() + " default");
            if (Double.isInfinite(p.range().most())) {
                continue; // --tp-max-wait: Infinity is a value (until the vehicle moves), its least the record's
            }
            Object beyond = t == double.class ? (Object) (p.range().most() * 10 + 1)
                    : t == int.class ? (Object) (int) (p.range().most() + 1) : (Object) (long) (p.range().most() + 1);
            Map<MatchParameter, Object> v = new HashMap<>(Map.of(p, beyond));
            if (p.name().startsWith("min-")) {
                v.put(named("max-axis"), beyond); // the window's least axes are at most its greatest
            }
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> {
                MatchParameters.matchOptions(v);
                MatchParameters.tripOptions(v);
                MatchParameters.loadOptions(v);
            }, p.flag() + " " + beyond);
            assertTrue(MatchParameters.inNames(e.getMessage(), "--").startsWith(p.flag() + " must be in "),
                    e.getMessage());
        }
    }

    @Test
    void defaultsAreTheRecordsDefaults() {
        assertEquals(5.0, MatchParameters.defaultValue(named("min-distance")));
        assertEquals("2", named("tp-lag").format(MatchParameters.defaultValue(named("tp-lag"))));
        assertEquals("0.05", named("eps-angle").format(MatchParameters.defaultValue(named("eps-angle"))));
        assertEquals("grid", named("window-index").format(MatchParameters.defaultValue(named("window-index"))));
        assertEquals(null, MatchParameters.defaultValue(named("time-column")));
        assertEquals(MatchOptions.defaults(), MatchParameters.matchOptions(Map.of()));
        assertSame(TripOptions.defaults().getClass(), MatchParameters.tripOptions(Map.of()).getClass());
        assertEquals(TripOptions.defaults(), MatchParameters.tripOptions(Map.of()));
    }

    @Test
    void valuesReachTheirComponentsAndTheRestKeepTheirDefaults() {
        Map<MatchParameter, Object> v = new HashMap<>();
        v.put(named("tp-radius"), 30.0);
        v.put(named("tp-lag"), named("tp-lag").codec().parse("full"));
        v.put(named("window-index"), SegmentIndex.STRTREE);
        v.put(named("wd"), 0.25);
        MatchOptions o = MatchParameters.matchOptions(v);
        assertEquals(30.0, o.tp().radiusM());
        assertTrue(o.tp().offline());
        assertEquals(SegmentIndex.STRTREE, o.stp().index());
        assertEquals(0.25, o.iwc().constantWd());
        assertEquals(TpParameters.defaults().sigmaM(), o.tp().sigmaM());
        assertEquals(30.0, MatchParameters.valueIn(o, named("tp-radius")));
        assertEquals("full", named("tp-lag").format(MatchParameters.valueIn(o, named("tp-lag"))));
        assertEquals(StpParameters.defaults().maxAxisM(), o.stp().maxAxisM());

        TripOptions t = MatchParameters.tripOptions(Map.of(named("time-column"), "gps_time", named("time-unit"),
                EpochUnit.MS, named("skip-bad-rows"), true));
        assertEquals("gps_time", t.columns().time());
        assertEquals(EpochUnit.MS, t.epochUnit());
        assertTrue(t.skipBadRows());
        assertEquals(null, t.columns().latitude());
    }

    @Test
    void valuesAreCheckedTogetherByTheirRecordAndToldByTheirNames() {
        // 2 m of max axis is refused against the 5 m minima, whichever is set first
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> MatchParameters.matchOptions(Map.of(named("max-axis"), 2.0)));
        assertEquals("--max-axis (2.0 m) must be at least --min-distance and --min-axis",
                MatchParameters.inNames(e.getMessage(), "--"));
        // set together they pass, though any one of them alone is refused
        MatchOptions o = MatchParameters.matchOptions(Map.of(named("max-axis"), 2.0, named("min-distance"), 1.0,
                named("min-axis"), 1.0));
        assertEquals(2.0, o.stp().maxAxisM());
    }

    @Test
    void helpSaysTheUnitAndTheDefault() {
        assertEquals("TP: candidates are the segments within this distance of a fix [m] (default: 80).",
                named("tp-radius").description("80"));
        assertEquals("Floor of the angles a and b before their reciprocals are taken (AV, iwc) [rad] (default: 0.05, "
                + "about 3 degrees).", named("eps-angle").description("0.05"));
        assertThrows(IllegalArgumentException.class, () -> named("tp-lag").codec().parse("3"));
        assertThrows(IllegalArgumentException.class, () -> named("zone").codec().parse("Mars/Olympus"));
    }
}
