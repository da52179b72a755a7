# A chunk of mono audio (e.g. 100 ms), published on /hrc/audio for the dialogue's speech recogniser.
Header header
uint32 sample_rate    # Hz; the recogniser takes 16000
int16[] samples
