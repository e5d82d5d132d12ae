// app/cli/verb_lesson.cpp: `rasterstep-cli lesson [ID] [--step K]`: a lesson's steps, where
// each puts the timeline, and each question's answer as core computes it, for a lecturer
// preparing a class. With no ID, the lessons there are.
#include <iostream>

#include "app/cli/verbs.h"
#include "core/io/load_error.h"
#include "core/io/lesson_json.h"
#include "core/pipeline/pipeline.h"
#include "core/scene/stage_size.h"

namespace rs::cli {

namespace {
struct LessonOptions {
    std::string id;
    int step = -1;  // -1: every step
};
}  // namespace

Action addLessonVerb(CLI::App& app) {
    auto o = std::make_shared<LessonOptions>();
    CLI::App* verb = app.add_subcommand("lesson", "A lesson's steps and its questions' answers, as core computes them");
    verb->add_option("id", o->id, "The lesson's id or file name (none: list the lessons)");
    verb->add_option("--step", o->step, "Only this step (1-based)")->check(CLI::Range(1, 1000));
    return [o]() {
        if (o->id.empty()) {
            // Every lesson that loads is listed; one that does not is named on stderr, one line
            // each, and the list ends in exit 1 (not half a list and exit 2).
            int bad = 0;
            for (const std::string& file : lessonFiles()) {
                try {
                    Lesson l = loadLesson(file);
                    std::cout << l.id << ": " << l.title << " (" << l.topic << ")\n";
                } catch (const std::exception& e) {
                    std::cerr << "rasterstep-cli: " << e.what() << "\n";
                    ++bad;
                }
            }
            return bad ? 1 : 0;
        }
        Lesson lesson = loadLesson(findLesson(o->id));
        if (o->step > int(lesson.steps.size()))
            throw UsageError("--step: lesson " + lesson.id + " has " + std::to_string(lesson.steps.size()) + " steps, not " +
                             std::to_string(o->step));
        Timeline timeline;
        Scene stage = stagedScene(lesson.scene);  // where the app finds the places: its stage
        record(stage, timeline);
        // Every step's place first: one that points nowhere in its scene's timeline (stage 99,
        // a polygon past the last) is the lesson's error, before anything is printed.
        std::vector<std::int64_t> at(lesson.steps.size());
        for (int i = 0; i < int(lesson.steps.size()); ++i) {
            const LessonStep& s = lesson.steps[std::size_t(i)];
            Timeline own;
            if (s.scene) record(stagedScene(*s.scene), own);
            at[std::size_t(i)] = resolveStep(s.scene ? own : timeline, s.at);
            if (at[std::size_t(i)] < -1)
                throw LoadError(findLesson(o->id) + ": steps[" + std::to_string(i) + "].at: \"" + s.at +
                                "\" is no place in the step's scene's timeline (" +
                                std::to_string((s.scene ? own : timeline).stepCount()) + " steps)");
        }
        std::cout << lesson.title << " (" << lesson.topic << ")\nscene: "
                  << (lesson.sceneFile.empty() ? "inline" : lesson.sceneFile) << ", " << timeline.stepCount() << " steps, staged at "
                  << stage.width << " x " << stage.height << "\n";
        for (int i = 0; i < int(lesson.steps.size()); ++i) {
            if (o->step > 0 && i + 1 != o->step) continue;
            const LessonStep& s = lesson.steps[std::size_t(i)];
            std::cout << "\nstep " << i + 1 << " of " << lesson.steps.size() << ", at " << s.at << " (timeline step "
                      << at[std::size_t(i)] << (s.scene ? " of " + s.sceneFile : std::string())
                      << "):\n  " << s.text << "\n";
            if (!s.highlight.empty()) {
                std::cout << "  highlights:";
                for (const std::string& h : s.highlight) std::cout << " " << h;
                std::cout << "\n";
            }
        }
        if (o->step > 0) return 0;
        for (const LessonSwitch& s : lesson.switches) std::cout << "\nbreak it: " << s.name << ": " << s.says << "\n";
        for (const LessonQuestion& q : lesson.questions) {
            LessonAnswer a = answer(lesson, q);
            std::cout << "\nquestion " << q.id << ": " << q.ask << "\n  answer:";
            for (double v : a.values) std::cout << " " << v;
            std::cout << " (within " << q.tolerance << ")\n  worked: " << a.worked << "\n";
        }
        return 0;
    };
}

}  // namespace rs::cli
