# Lexicon of the route instruction interpreter: the "knowledge database" of the paper.
#
# Words are matched case-insensitively; apostrophes are dropped and hyphens split words, so
# "McDonald's" matches "mcdonalds" and "town-hall" matches "town hall". A word or phrase may
# have several meanings (e.g. a direction and a preposition); the syntax decides.
# docs/ril.md explains how every entry is used.

# RIL commands (Table 1 of the paper). 'syntax' is Table 1's argument list: mandatory slots
# bare, optional ones in [], alternatives joined by |. Slot kinds: Count, Pre, Direction,
# Landmark, numbered as in the paper. 'action' is the script primitive it generates;
# 'relation' and 'region' are the defaults used when the instruction names none
# ('free_relation': the relation of a motion that names no landmark).
# 'defaults' repair a wrong instruction whose mandatory slot is missing; a missing slot
# without a default makes the instruction be skipped.
commands:
  START:
    syntax: "[Pre1|Direction], Landmark1, [Pre2], [Landmark2]"
    action: BE_AT
    relation: LOC
    region: AT
  STOP:
    syntax: "Pre1|Direction, Landmark1, [Pre2], [Landmark2]"
    action: BE_AT
    relation: LOC
    region: AT
    defaults: {Pre1|Direction: AT}
  BE:
    syntax: "Pre1|Direction, Landmark1, [Pre2], [Landmark2]"
    action: BE_AT
    relation: LOC
    region: AT
    defaults: {Pre1|Direction: AT}
  GO:
    syntax: "[Count], [Pre1|Direction], [Landmark1], [Pre2], [Landmark2]"
    action: GO
    opens_segment: true
    relation: TO
    free_relation: LOC
    region: FORWARD
  CROSS:
    syntax: "[Pre1], Landmark1, [Pre2], [Landmark2]"
    action: GO
    opens_segment: true
    relation: VIA
    region: ACROSS
    defaults: {Landmark1: Street}
  PASS:
    syntax: "[Pre1], Landmark1, [Direction], [Pre2], [Landmark2]"
    action: VIEW
    relation: LOC
    region: NEAR
  FOLLOW:
    syntax: "[Landmark1], Pre, Landmark2"
    action: GO
    opens_segment: true
    relation: ALONG
    region: AT
    defaults: {Pre: TO}
  ROTATE:
    syntax: "Direction, Pre, Landmark"
    action: CH_ORIENT
    relation: TO
    region: FORWARD
    defaults: {Pre: AROUND}
  TURN:
    syntax: "[Count], [Pre1], Direction, [Pre2], [Landmark]"
    action: CH_ORIENT
    relation: TO
    region: FORWARD

# Directions, in the robot's own (extrinsic, viewer-centred) frame.
directions:
  LEFT: [left]
  RIGHT: [right]
  FORWARD: [forward, forwards, ahead, straight, straight on, straight ahead, onward, onwards,
            down the street, along the street, down the road, along the road]
  BACKWARD: [backward, backwards, back]

# Prepositions: the spatial relation they introduce. class is one of goal, source, course,
# shape, location. 'region' is the region of the landmark the relation refers to; without
# one, the direction of the instruction or the command's default region is used. 'binary'
# prepositions take two landmarks (BETWEEN Lidl AND KarStadt). 'side' prepositions only
# introduce a direction in English ("on your left") and are dropped there.
prepositions:
  TO:      {relation: TO, class: goal, words: [to, towards, toward, up to, till, until]}
  INTO:    {relation: TO, class: goal, region: IN, words: [into, onto]}
  FROM:    {relation: FROM, class: source, region: AT, words: [from]}
  OUT_OF:  {relation: FROM, class: source, region: IN, words: [out of]}
  PAST:    {relation: VIA, class: course, region: PAST, words: [past, by]}
  THROUGH: {relation: VIA, class: course, region: IN, words: [through]}
  ACROSS:  {relation: VIA, class: course, region: ACROSS, words: [across, over]}
  ALONG:   {relation: ALONG, class: shape, region: AT, words: [along, down]}
  AROUND:  {relation: AROUND, class: shape, region: AT, words: [around, round]}
  AT:      {relation: LOC, class: location, region: AT, words: [at], side: true}
  ON:      {relation: LOC, class: location, region: AT, words: [on], side: true}
  NEAR:    {relation: LOC, class: location, region: NEAR, words: [near, next to, beside, close to]}
  FRONT:   {relation: LOC, class: location, region: FRONT, words: [in front of, before]}
  BEHIND:  {relation: LOC, class: location, region: BACK, words: [behind]}
  OPPOSITE: {relation: LOC, class: location, region: OPPOSITE, words: [opposite]}
  BETWEEN: {relation: LOC, class: location, region: BETWEEN, binary: true, words: [between]}
  AND:     {relation: LOC, class: location, region: AT, conjunction: true, words: [and]}

# Counts: "the second right" = $GO(2, RIGHT). Digits (1, 2, 3, ...) are counts too.
counts:
  1: [first, 1st, once]
  2: [second, 2nd, twice]
  3: [third, 3rd]
  4: [fourth, 4th]
  5: [fifth, 5th]
  6: [sixth, 6th]

# Landmarks of the miniature city (../shared/CITY.md). name: Fig. 4 spelling. class: Shape,
# Color, Symbol or Texture. definite: a unique object; indefinite ones look alike (all 16
# crossroads). appearance: the model anchoring loads (landmark_anchoring/models/).
landmarks:
  - name: TownHall
    class: Shape
    definite: true
    appearance: townhall
    synonyms: [town hall, city hall]
  - name: KarStadt
    class: Symbol
    definite: true
    appearance: karstadt
    synonyms: [the Karstadt store, Karstadt shop, Karstadt department store]
  - name: Lidl
    class: Symbol
    definite: true
    appearance: lidl
    synonyms: [Lidl supermarket, Lidl store, Lidl market]
  - name: BurgerKing
    class: Symbol
    definite: true
    appearance: burgerking
    synonyms: [Burger King, Burger King restaurant]
  - name: Parking
    class: Color
    definite: true
    appearance: parking
    synonyms: [parking place, parking lot, car park, parking area]
  - name: RailwayStation
    class: Shape
    definite: true
    appearance: railwaystation
    synonyms: [railway station, train station, station]
  - name: McDonalds
    class: Symbol
    definite: true
    appearance: mcdonalds
    synonyms: [McDonald's, McDonald's restaurant]
  - name: Saturn
    class: Symbol
    definite: true
    appearance: saturn
    synonyms: [Saturn store, Saturn shop]
  - name: Building
    class: Texture
    definite: false
    appearance: building
    synonyms: [house]
  - name: CrossRoads
    class: Color
    definite: false
    appearance: crossroads
    synonyms: [crossroad, intersection, junction]
  - name: Street
    class: Color
    definite: false
    appearance: street
    synonyms: [road]

# The controlled-English front end (docs/ril.md, "Controlled English").
english:
  # Verb forms and the RIL command they express.
  verbs:
    START: [begin, begins, start, starts, starting]
    STOP: [stop, stops, arrive, arrives, arriving, end, ends]
    BE: [be, reach, reaches, reaching, stand, stands, standing]
    GO: [go, goes, going, walk, walks, walking, move, moves, moving, head, heads, heading,
         proceed, proceeds, take, takes, taking]
    CROSS: [cross, crosses, crossing]
    PASS: [pass, passes, passing, see, sees, seeing]
    FOLLOW: [follow, follows, following]
    ROTATE: [rotate, rotates, rotating, circle, circles, circling]
    TURN: [turn, turns, turning]
  # Forms of "to be": an instruction only when the clause names a landmark.
  weak_verbs: [is, are, am, was]
  # Continue the current walk: "go on", "keep walking".
  continuation: [go on, walk on, move on, keep, keeps, continue, continues, carry on, still]
  # Words that end a clause and start the next one.
  clause_breaks: [and, then, and then, afterward, afterwards, after that]
  # "until ...": the rest of the clause is where the walk ends.
  until: [until, till, up to]
  # Marks the position just described as the destination.
  destination: [destination, goal, target]
  # Articles and possessives skipped between a preposition and its landmark or direction.
  determiners: [the, a, an, its, your, his, her, their, this, that, next]
