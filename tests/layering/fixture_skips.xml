<?xml version="1.0" encoding="UTF-8"?>
<testsuite name="fixture" tests="3" failures="0" disabled="0" skipped="2" hostname="" time="0">
	<testcase name="RenderCommandTest.VideoWithRealFfmpegIsAnMp4OfEveryFrame" classname="RenderCommandTest.VideoWithRealFfmpegIsAnMp4OfEveryFrame" time="0.02" status="notrun">
		<skipped message="SKIP_REGULAR_EXPRESSION_MATCHED"/>
		<system-out>[ RUN      ] RenderCommandTest.VideoWithRealFfmpegIsAnMp4OfEveryFrame
../../tests/cli/render_command_test.cpp:410: Skipped
ffmpeg is not installed (apt-get install ffmpeg to run this test)
[  SKIPPED ] RenderCommandTest.VideoWithRealFfmpegIsAnMp4OfEveryFrame (23 ms)
</system-out>
	</testcase>
	<testcase name="Renderer.BandsLeaveNoSeam" classname="Renderer.BandsLeaveNoSeam" time="0.01" status="notrun">
		<skipped message="SKIP_REGULAR_EXPRESSION_MATCHED"/>
		<system-out>[ RUN      ] Renderer.BandsLeaveNoSeam
../../tests/renderer/renderer_test.cpp:225: Skipped
no GL context can be made: No OpenGL context could be created
[  SKIPPED ] Renderer.BandsLeaveNoSeam (1 ms)
</system-out>
	</testcase>
	<testcase name="Renderer.RendersAreByteIdenticalAcrossCallsAndRenderers" classname="Renderer.RendersAreByteIdenticalAcrossCallsAndRenderers" time="0.2" status="run">
		<system-out>[       OK ] Renderer.RendersAreByteIdenticalAcrossCallsAndRenderers (200 ms)
</system-out>
	</testcase>
</testsuite>
