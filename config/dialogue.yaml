# The collision dialogue (hrc_tree.dialogue.DialogueConfig; docs/DESIGN.md §7). Every key is optional; the
# defaults are these values. Seconds unless noted.

answer_timeout: 5.0        # after the question has been said: silence this long counts as no answer
retries: 1                 # times the question is asked again (silence, or words that are neither)
follow_up: true            # after a 'no': ask "Should I place the X?" if the person leaves X alone
follow_up_timeout: 10.0    # ... for this long (X neither started nor done); keep it below the
                           #     engine's yield_hold (15 s), or the robot may take X back unasked
speech_timeout: 15.0       # a line counts as said after this long even if the TTS never reports it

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
  min_coverage: 0.6        # the recognised words must span this share of the voiced audio ...
  min_score: -7.0          # ... with this mean acoustic score per frame (nats, relative to the
                           #     best senone); otherwise the answer is unclear and is asked again
  yes_min_coverage: 0.85   # the same, stricter, for a 'yes' (it takes the object from the person)
  yes_min_score: -5.5
