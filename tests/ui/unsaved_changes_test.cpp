// The unsaved-changes flow as a state machine: every path through the question.
#include "ui/unsaved_changes.hpp"

#include <gtest/gtest.h>

namespace mp {
namespace {

using Step = UnsavedChanges::Step;

TEST(UnsavedChanges, CleanDocumentsRunAtOnce) {
    UnsavedChanges flow;
    EXPECT_EQ(flow.request(PendingAction::quit, false), Step::run);
    EXPECT_EQ(flow.pending_run(), PendingAction::quit);
    EXPECT_TRUE(flow.idle());
}

TEST(UnsavedChanges, DontSaveRunsCancelForgets) {
    UnsavedChanges flow;
    EXPECT_EQ(flow.request(PendingAction::new_scene, true), Step::ask);
    EXPECT_TRUE(flow.asking());
    EXPECT_EQ(flow.waiting(), PendingAction::new_scene);
    EXPECT_EQ(flow.answer_dont_save(), Step::run);
    EXPECT_EQ(flow.pending_run(), PendingAction::new_scene);
    EXPECT_EQ(flow.request(PendingAction::open, true), Step::ask);
    flow.answer_cancel();
    EXPECT_TRUE(flow.idle());
    EXPECT_EQ(flow.pending_run(), std::nullopt);
    EXPECT_EQ(flow.saved(true), Step::none) << "a later plain save runs nothing";
}

TEST(UnsavedChanges, SaveThenRunOnlyWhenTheSaveWorked) {
    UnsavedChanges flow;
    ASSERT_EQ(flow.request(PendingAction::quit, true), Step::ask);
    EXPECT_EQ(flow.answer_save(true), Step::save);
    EXPECT_EQ(flow.saved(true), Step::run);
    EXPECT_EQ(flow.pending_run(), PendingAction::quit);
    ASSERT_EQ(flow.request(PendingAction::quit, true), Step::ask);
    ASSERT_EQ(flow.answer_save(true), Step::save);
    EXPECT_EQ(flow.saved(false), Step::none) << "a failed save does not quit";
    EXPECT_TRUE(flow.idle());
}

TEST(UnsavedChanges, UntitledSavesChooseAFileFirst) {
    UnsavedChanges flow;
    ASSERT_EQ(flow.request(PendingAction::open, true), Step::ask);
    EXPECT_EQ(flow.answer_save(false), Step::choose_file);
    EXPECT_EQ(flow.waiting(), PendingAction::open);
    EXPECT_EQ(flow.saved(true), Step::run);
    EXPECT_EQ(flow.pending_run(), PendingAction::open);
    ASSERT_EQ(flow.request(PendingAction::open, true), Step::ask);
    ASSERT_EQ(flow.answer_save(false), Step::choose_file);
    flow.dialog_closed();
    EXPECT_TRUE(flow.idle()) << "closing the dialog abandons the open";
    EXPECT_EQ(flow.saved(true), Step::none);
}

TEST(UnsavedChanges, ClosingADialogDoesNotCancelTheQuestion) {
    UnsavedChanges flow;
    ASSERT_EQ(flow.request(PendingAction::quit, true), Step::ask);
    flow.dialog_closed(); // some other dialog: the question is still up
    EXPECT_TRUE(flow.asking());
}

} // namespace
} // namespace mp
