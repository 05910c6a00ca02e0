package io.github.stpiwc.osm;

import static org.junit.jupiter.api.Assertions.assertEquals;

import io.github.stpiwc.network.RoadEdge;
import io.github.stpiwc.network.RoadNetwork;
import java.nio.file.Path;
import java.util.Map;
import java.util.function.Function;
import java.util.stream.Collectors;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * Each rule of the car profile (README, Inputs) on a hand-made map of one way per rule: whether
 * the way is kept, and which of its directions may be driven; the profile {@code all} keeps every
 * way with the thesis's oneway rule.
 */
class CarProfileTagsTest {

    private static final Path MAP = Path.of("src/test/resources/io/github/stpiwc/osm/car_profile.osm");

    private static Map<Long, RoadEdge> car;
    private static Map<Long, RoadEdge> all;

    @BeforeAll
    static void read() {
        car = byWay(new OsmReader(RoadProfile.CAR).read(MAP));
        all = byWay(new OsmReader(RoadProfile.ALL).read(MAP));
    }

    private static Map<Long, RoadEdge> byWay(RoadNetwork n) {
        return n.edges().stream().collect(Collectors.toMap(RoadEdge::wayId, Function.identity()));
    }

    private static String seen(Map<Long, RoadEdge> ways, long wayId) {
        RoadEdge e = ways.get(wayId);
        return e == null ? "dropped" : e.oneway().name();
    }

    @ParameterizedTest(name = "way {0}, {3}: car {1}, all {2}")
    @CsvSource(delimiter = '|', textBlock = """
            100 | NO       | NO       | highway=residential (a residential road, no other tag)
            101 | NO       | NO       | highway=track (a track without tracktype)
            102 | NO       | NO       | highway=track tracktype=grade1 (a grade1 track)
            103 | NO       | NO       | highway=track tracktype=grade2 (a grade2 track)
            104 | NO       | NO       | highway=track tracktype=grade3 (a grade3 track)
            105 | dropped  | NO       | highway=track tracktype=grade4 (a grade4 track)
            106 | dropped  | NO       | highway=track tracktype=grade5 (a grade5 track)
            107 | dropped  | NO       | highway=footway (a footway)
            108 | dropped  | NO       | highway=residential access=no
            109 | dropped  | NO       | highway=residential access=private
            110 | dropped  | NO       | highway=residential access=agricultural
            111 | dropped  | NO       | highway=residential access=forestry
            112 | NO       | NO       | highway=residential access=destination
            113 | NO       | NO       | highway=residential access=no vehicle=yes (vehicle allows what access closes)
            114 | NO       | NO       | highway=residential access=no motor_vehicle=yes (motor_vehicle allows what access closes)
            115 | NO       | NO       | highway=residential access=no motorcar=yes (motorcar allows what access closes)
            116 | dropped  | NO       | highway=residential vehicle=no
            117 | dropped  | NO       | highway=residential motor_vehicle=no
            118 | dropped  | NO       | highway=residential motorcar=private
            119 | NO       | NO       | highway=residential motor_vehicle=no motorcar=destination (motorcar allows what motor_vehicle closes)
            120 | dropped  | NO       | highway=residential motorcar=no access=yes (motorcar closes what access allows)
            121 | dropped  | NO       | highway=track motor_vehicle=agricultural;forestry (a list of closing values)
            122 | dropped  | NO       | highway=service service=emergency_access
            123 | NO       | NO       | highway=service service=driveway
            124 | dropped  | NO       | highway=service area=yes
            125 | FORWARD  | FORWARD  | highway=residential oneway=yes
            126 | FORWARD  | FORWARD  | highway=residential oneway=true
            127 | FORWARD  | FORWARD  | highway=residential oneway=1
            128 | BACKWARD | BACKWARD | highway=residential oneway=-1
            129 | BACKWARD | BACKWARD | highway=residential oneway=reverse
            130 | NO       | NO       | highway=residential oneway=no
            131 | NO       | NO       | highway=residential oneway=false
            132 | NO       | NO       | highway=residential oneway=0
            133 | NO       | NO       | highway=residential oneway=reversible (an oneway value it does not know)
            134 | FORWARD  | NO       | highway=residential oneway:motorcar=yes
            135 | NO       | FORWARD  | highway=residential oneway=yes oneway:motorcar=no (oneway:motorcar=no over oneway=yes)
            136 | BACKWARD | NO       | highway=residential oneway:motorcar=-1
            137 | BACKWARD | NO       | highway=residential vehicle:forward=no
            138 | FORWARD  | NO       | highway=residential vehicle:backward=no
            139 | BACKWARD | NO       | highway=residential motor_vehicle:forward=no
            140 | FORWARD  | NO       | highway=residential motor_vehicle:backward=no
            141 | NO       | NO       | highway=residential vehicle:backward=no motor_vehicle:backward=yes (motor_vehicle:backward allows what vehicle:backward closes)
            142 | dropped  | FORWARD  | highway=residential oneway=yes motor_vehicle:forward=no (no direction left)
            143 | FORWARD  | FORWARD  | highway=tertiary junction=roundabout
            144 | FORWARD  | FORWARD  | highway=tertiary junction=circular
            145 | BACKWARD | BACKWARD | highway=tertiary junction=roundabout oneway=-1 (an explicit oneway over a roundabout's)
            146 | FORWARD  | FORWARD  | highway=motorway (a motorway)
            147 | NO       | NO       | highway=motorway oneway=no (a motorway with oneway=no)
            148 | NO       | NO       | highway=motorway_link (a motorway link)
            149 | FORWARD  | FORWARD  | highway=track tracktype=grade2 oneway=yes (a oneway track)
            """)
    void eachTagIsReadAsTheRuleTableSays(long wayId, String carExpected, String allExpected, String tags) {
        assertEquals(carExpected, seen(car, wayId), "car: " + tags);
        assertEquals(allExpected, seen(all, wayId), "all: " + tags);
    }
}
