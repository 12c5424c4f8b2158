"""The synthetic talker's script: 1-syllable words, 2-syllable words and short sentences,
like the thesis corpus (chapter 4: 152 one-syllable words, 156 two-syllable words, 105 sentences)."""

ONE_SYLLABLE = (
    "bed", "cat", "dog", "fish", "moon", "boat", "chair", "shoe", "wood", "map", "pool", "bird",
    "rope", "jam", "thumb", "watch", "beach", "vote", "ship", "mouth", "leaf", "queen", "wave",
    "bowl", "tooth", "feet", "bath", "rich", "soup", "wheel", "judge", "cheese", "path", "moth",
    "van", "zoo", "foam", "web", "lip", "mop", "pipe", "ball", "wall", "yarn", "hat", "bee",
)

TWO_SYLLABLE = (
    "dagger", "tabloid", "window", "yellow", "pillow", "rabbit", "baby", "bubble", "shadow",
    "morning", "water", "paper", "mother", "father", "open", "over", "button", "pocket", "table",
    "velvet", "music", "mirror", "apple", "zebra", "thunder", "beaver", "muffin", "ocean",
    "garden", "pepper", "window", "ribbon", "cherry", "bamboo", "whisper", "meadow",
)

SENTENCES = (
    "the statue was closed to tourists sunday",
    "she sells sea shells by the shore",
    "we bought a boat in may",
    "the baby would not sleep",
    "move the map over the table",
    "bring me the yellow pillow",
    "my father plays the violin",
    "the bird flew past the window",
    "we will meet by the old mill",
    "the moon was bright that night",
    "put the cheese in the bowl",
    "a wave broke over the boat",
    "the judge read the verdict",
    "open the window in the morning",
    "the rabbit ate the apple",
    "please pass the pepper",
)
