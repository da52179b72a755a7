# The collision dialogue (hrc_tree.dialogue.DialogueConfig; docs/DESIGN.md §7). Every key is optional; the
# defaults are these values. Seconds unless noted.

answer_timeout: 5.0        # after the question has been said: silence this long counts as no answer
retries: 1                 # times the question is asked again (silence, or words that are neither)
follow_up: true            # after a 'no': ask "Should I place the X?" if the person leaves X alone
follow_up_timeout: 10.0    # ... for this long (X neither started nor done); keep it below the
                           #     engine's yield_hold (15 s), or the robot may take X back unasked
speech_timeout: 15.0       # a line counts as said after this long even if the TTS never reports it
echo_tail: 0.6             # barge-in: the recogniser listens while the robot asks; a clear answer is
                           #     taken at once, unclear words then and this long after the question
                           #     (an utterance begun while the robot spoke: its own voice) are ignored,
                           #     and so are words that are all the robot's own (its line, heard back)

tts:                       # the robot's voice (hrc_tree.speech.EspeakTTS, ~tts espeak)
  voice: en-us             # an espeak-ng voice: en, en-us, en-gb, en+f3, ...
  speed: 160               # words per minute
  pitch: 50                # 0-99

asr:                       # the yes/no recogniser (hrc_tree.speech.YesNoRecognizer, ~asr speech)
  threshold_db: 9.0        # a 10 ms frame is speech this far above the running noise estimate ...
  min_level_db: 30.0       # ... and above this level (dB re 1 LSB² of 16-bit audio; 30 ≈ -60 dBFS)
  end_silence: 0.2         # s of non-speech that end an utterance (most of the answer latency)
  min_speech: 0.1          # s: shorter bursts (clicks, knocks) are dropped
  max_speech: 5.0          # s: a longer utterance is cut here and decoded
  pre_roll: 0.2            # s of audio kept before the onset
  noise_floor: 10.0        # std dev in LSB of the noise mixed in before decoding (digital silence
                           #     from a synthesiser or a muted microphone upsets the recogniser)
  beam: 1.0e-60            # pocketsphinx's beams for the answer grammars (pruning of HMM states, of word
  word_beam: 1.0e-40       #     exits); wider than its defaults (1e-48, 7e-29): +2 points right on the bench
  all_senones: true        # score every senone in every frame (pocketsphinx's compallsen): the grammars'
                           #     scores then share one per-frame normaliser and compare; +6-8 points right
                           #     on the bench, a third of the no answers heard as a yes (bench/README.md)
                           # The answer's polarity: the grammar of the yes phrasings and the one of the
                           # no phrasings decode the whole utterance, a free phone loop decodes it as
                           # it is spoken; scores are pocketsphinx's per 10 ms frame. Tuned on a run of
                           # the bench's tune split (bench/README.md); a yes must be clear, a no less so
                           # (a no yields the object to the person, as an unanswered question does).
  yes_margin: 4.5          # a yes beats the best no path (there must be one) by at least this ...
  yes_free: 12.0           # ... the phone loop beats it by at most this ...
  yes_score: 16.0          # ... and the first less the second is at least this (off-question speech
                           #     passed the first two as a yes: "look at that" heard as "go ahead thanks")
  no_margin: 0.1           # a no beats the best yes path by at least this ...
  no_free: 100.0           # ... and the phone loop beats it by at most this (in effect off)

answers:                   # what the person may answer (hrc_tree.dialogue.Vocabulary); add your own.
                           # The whole utterance must split into these phrasings and fillers, all of
                           # one polarity: unknown words, fillers alone, or yes and no together are
                           # unclear (asked again), never a yes. A yes phrasing may not start or end
                           # a no phrasing ("of course" / "of course not"): a 'no' cut short at a
                           # pause would read as a yes; nor hold a negation ("why not": heard for
                           # "don't grab it" on the bench). Without this section: the five words of
                           # each polarity of hrc_tree.dialogue.YES_WORDS / NO_WORDS. Every word must be in
                           # pocketsphinx's dictionary (the recogniser says which are not).
                           # No filler may sound like an answer with a sound lost: "oh" (no), "so".
  "yes": [
    "yes", "yeah", "yep", "yup", "sure", "go ahead",
    "yes please", "yeah sure", "sure go ahead", "yes you can", "go for it", "please do",
    "yes go ahead", "yeah go ahead", "yes sure", "yes of course", "okay go ahead", "you can",
    "yes you may", "yes do it", "yeah do it", "yes take it", "please take it", "sure take it",
    "yes grab it", "please grab it", "sure grab it", "sure thing", "yes definitely", "yes absolutely",
    "yeah please", "yeah you can", "sure you can", "please go ahead", "go right ahead", "by all means",
    "yes please do", "sure please do", "yeah go for it", "yes go for it",
    "yes that would be great", "that would be great", "yes i would like that", "yes thank you", "yes yes", "yeah yeah",
    "you may", "yes you should", "yeah grab it", "yes it's yours", "it's yours",
    "yes help me", "please help me"
  ]
  "no": [
    "no", "nope", "nah", "no thanks", "no thank you", "no no",
    "no i'll do it", "i'll do it", "i will", "i will do it", "i've got it", "i got it",
    "i have it", "leave it", "leave it to me", "let me", "let me do it", "let me take it",
    "let me grab it", "don't", "please don't", "don't grab it", "don't take it", "don't do it",
    "no don't", "no please don't", "no leave it", "no let me", "no i've got it", "no i got it",
    "not now", "no not now", "no way", "no need", "no it's mine", "it's mine",
    "that's mine", "i'll take it", "i'll grab it", "i'll get it", "i'm getting it", "i'm taking it",
    "no i'm taking it", "stop", "no stop", "don't touch it", "hands off", "not you",
    "no i will", "i want to do it", "i'd rather do it", "i can do it", "no i can do it", "no need thanks",
    "i'm on it", "definitely not", "absolutely not", "of course not", "please leave it", "no that's mine"
  ]
  fillers: [
    "um", "uh", "er", "hmm", "well", "okay", "alright", "please", "thanks", "thank you"
  ]
